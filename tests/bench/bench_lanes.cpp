// Benchmark (issue 18): the scalar simulator beside the lane simulator, in
// one run, on one core, steps per second per core (scenario steps / wall).
//
//   bench_lanes [seconds simulated per scenario] [scenarios, default simd::kGroupLanes]
//
// 1. the raw plant (RK4, actuator present, a fixed valve command, the road
//    table on the stage grid): one scenario at a time vs simd::kLanes at once;
// 2. the passive car, the whole loop (simulate vs simulate_lanes);
// 3. HOSM-NSTSM closed loop at the default 5 kHz sampling, every scenario
//    its own gains and its own road (simulate vs simulate_lanes), and the
//    same with the roads shared (particles on one realisation); with more
//    than kLanes scenarios the lanes run as pair groups (simd::Pair), with more
//    than 2 kLanes as triples where the build's groups have three vectors;
//    skyhook, I-HOSM, the ANN and RAISC on one road (their laws in lanes too;
//    RAISC's classifier lane by lane); HOSM-NSTSM, skyhook and RAISC on one
//    road through the realistic suite's sensors and the Kalman filter
//    (sensors, filter and law in lanes), and HOSM-NSTSM with a late stroke
//    sensor and a slow body accelerometer (the filter in lanes, the sensor
//    banks lane by lane), beside the true-state
//    lines; what estimation costs in lanes (issue 13): true states, the
//    realistic sensors read directly, through the Kalman filter and
//    through Levant's differentiator, five interleaved rounds, median ratios;
// 4. the road table (make_road) against one run's cost: what sharing it saves;
// 5. where a HOSM-NSTSM lane-step goes: its law alone in lanes (the default
//    gains, inputs like a run's, per lane-step at the 5 kHz control rate)
//    and the lanes' exp and log per vector, beside Eigen's packet exp and
//    log and the closed loop's lane-step of line 3 (what a cheaper exp/log
//    could save, issue 18);
// 6. the sensors' normal draws: a lane group's (NormalLanes) per lane-draw
//    against Boost's scalar ziggurat on the same streams (issue 13).
// The lane results are checked equal to the scalar ones (bits) before the
// figures are printed.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/control/hosm_law.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/random/normal_lanes.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/simd/lanes.hpp"

using namespace raisc;
using Clock = std::chrono::steady_clock;
using simd::kLanes;
using simd::Vec;

static double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

namespace {

struct Timing {
  double scalar_s = 0, lanes_s = 0;
  long steps = 0;
};

/// The configurations' runs: scalar one by one, then in lanes; checks bits.
Timing time_runs(const std::vector<ScenarioConfig>& cfgs, bool share_road) {
  std::vector<std::unique_ptr<PreparedRun>> runs;
  std::shared_ptr<const RoadSignal> shared = share_road ? scenario_road(cfgs[0]) : nullptr;
  for (const auto& c : cfgs) runs.push_back(prepare_run(c, std::nullopt, shared));
  Timing t;
  std::vector<SimResult> scalar;
  auto t0 = Clock::now();
  for (const auto& r : runs) scalar.push_back(simulate(r->setup));
  t.scalar_s = since(t0);
  t0 = Clock::now();
  run_prepared(runs);
  t.lanes_s = since(t0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    t.steps += scalar[i].steps;
    if (!(scalar[i].metrics == runs[i]->run.result.metrics)) {
      std::fprintf(stderr, "bench_lanes: lane %zu differs from its scalar run (rms %.17g vs %.17g, %s / %s)\n", i,
                   runs[i]->run.result.metrics.rms_body_acc, scalar[i].metrics.rms_body_acc,
                   runs[i]->run.result.message.c_str(), scalar[i].message.c_str());
      std::exit(1);
    }
  }
  return t;
}

/// Lanes only: run_prepared's time for the configurations (prepared outside it).
double lanes_seconds(const std::vector<ScenarioConfig>& cfgs, const std::shared_ptr<const RoadSignal>& road) {
  std::vector<std::unique_ptr<PreparedRun>> runs;
  for (const auto& c : cfgs) runs.push_back(prepare_run(c, std::nullopt, road));
  const auto t0 = Clock::now();
  run_prepared(runs);
  return since(t0);
}

/// "median (lowest to highest)" of ratios - 1, in per cent.
void print_cost(const char* what, std::vector<double> ratio) {
  std::sort(ratio.begin(), ratio.end());
  std::printf("  %-46s %+6.1f %% (median of %zu; %+.1f to %+.1f)\n", what, 100.0 * (ratio[ratio.size() / 2] - 1.0),
              ratio.size(), 100.0 * (ratio.front() - 1.0), 100.0 * (ratio.back() - 1.0));
}

void print(const char* what, const Timing& t) {
  std::printf("%-44s scalar %6.2f M steps/s   lanes %6.2f M steps/s   ratio %.2fx\n", what, t.steps / t.scalar_s / 1e6,
              t.steps / t.lanes_s / 1e6, t.scalar_s / t.lanes_s);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 20.0;
  const int n = argc > 2 ? std::atoi(argv[2]) : simd::kGroupLanes;  // one group of the widest kind
  if (!(duration > 0 && duration <= 1000) || n < 1 || n > 1024) {
    std::fprintf(stderr, "usage: bench_lanes [seconds 0..1000] [scenarios 1..1024]\n");
    return 2;
  }
  std::printf("bench_lanes: %d lanes a vector, groups of up to %d (%d vectors), %d scenarios of %g s, dt 1e-4 s, one core\n",
              kLanes, simd::kGroupLanes, simd::kGroupVectors, n, duration);

  // 1. The raw plant kernels.
  {
    ScenarioConfig c;
    c.road.road_class = "C";
    c.simulation.duration = duration;
    const auto road = scenario_road(c);
    const long steps = std::lround(duration / 1e-4);
    const RoadSampler xf(*road, 0.5e-4);
    std::vector<double> tab(static_cast<std::size_t>(2 * steps + 3));
    for (long k = 0; k < 2 * steps + 3; ++k) tab[static_cast<std::size_t>(k)] = xf(k);
    const QuarterCar plant{VehicleParams{}, ActuatorParams{}};
    double sum = 0;
    auto t0 = Clock::now();
    for (int lane = 0; lane < kLanes; ++lane) {
      PlantState s;
      for (long k = 0; k < steps; ++k) plant.rk4_step<true>(s, tab[2 * k], tab[2 * k + 1], tab[2 * k + 2], 1e-6, 1e-4);
      sum = s.xb;
    }
    const double ts = since(t0);
    PlantCoeffs<Vec> cv;
    {
      constexpr std::size_t m = sizeof(PlantCoeffs<double>) / sizeof(double);
      double tmp[m];
      Vec out[m];
      std::memcpy(tmp, &plant.coeffs(), sizeof tmp);
      for (std::size_t j = 0; j < m; ++j) out[j] = simd::broadcast(tmp[j], Vec{});
      std::memcpy(&cv, out, sizeof cv);
    }
    t0 = Clock::now();
    PlantStateT<Vec> sv;
    const Vec u = simd::broadcast(1e-6, Vec{});
    for (long k = 0; k < steps; ++k)
      plant_rk4_step<true>(cv, sv, simd::broadcast(tab[2 * k], Vec{}), simd::broadcast(tab[2 * k + 1], Vec{}),
                           simd::broadcast(tab[2 * k + 2], Vec{}), u, 1e-4);
    const double tl = since(t0);
    if (sv.xb[0] != sum) {
      std::fprintf(stderr, "bench_lanes: the raw lanes differ from the scalar plant\n");
      return 1;
    }
    print("raw plant (RK4, 5 states, road table)", {ts, tl, steps * kLanes});
  }

  // 2. and 3. Whole loops.
  std::vector<ScenarioConfig> passive, hosm, skyhook, ihosm, ann, raisc;
  for (int k = 0; k < n; ++k) {
    ScenarioConfig c;
    c.road.road_class = "C";
    c.simulation.duration = duration;
    c.simulation.seed = 100 + static_cast<std::uint64_t>(k);
    c.controller.type = "passive";
    passive.push_back(c);
    c.controller.type = "hosm";
    c.controller.hosm.kappa1 = 300.0 + 20.0 * (k % 30);  // within the gain ranges for any n
    c.controller.hosm.beta1 = 20.0 + k % 30;
    hosm.push_back(c);
    c.controller.type = "skyhook";
    c.controller.skyhook.c_sky = 1000.0 + 100.0 * (k % 30);
    skyhook.push_back(c);
    c.controller.type = "ihosm";
    c.controller.ihosm.k1 = 2.0 + 0.2 * (k % 30);
    ihosm.push_back(c);
    c.controller.type = "ann";
    c.controller.ann.w[2] = 0.3 + 0.02 * (k % 30);  // the body-velocity weight
    ann.push_back(c);
    c.controller.type = "raisc";  // the paper's Table 2 sets, the iso_psd classifier of results/paper
    c.controller.raisc.database = std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml";
    c.controller.raisc.classifier = std::string(RAISC_SOURCE_DIR) + "/results/paper/classifier_iso_psd.yaml";
    raisc.push_back(c);
  }
  print("passive car, whole loop (own roads)", time_runs(passive, false));
  print("HOSM-NSTSM closed loop, 5 kHz (own roads)", time_runs(hosm, false));
  const Timing hosm_one = time_runs(hosm, true);
  print("HOSM-NSTSM closed loop, 5 kHz (one road)", hosm_one);
  print("skyhook closed loop, 5 kHz (one road)", time_runs(skyhook, true));
  print("I-HOSM closed loop, 5 kHz (one road)", time_runs(ihosm, true));
  print("ANN closed loop, 5 kHz (one road)", time_runs(ann, true));
  print("RAISC online (classifier + sets), one road", time_runs(raisc, true));
  // The same designs on what a car measures: the realistic suite's sensors
  // and the Kalman filter (in lanes too), against the true-state lines above.
  auto hosm_measured = hosm, skyhook_measured = skyhook, raisc_measured = raisc;
  for (auto* set : {&hosm_measured, &skyhook_measured, &raisc_measured})
    for (ScenarioConfig& c : *set) c.sensors.suite = "realistic", c.sensors.estimator = "kalman";
  print("HOSM-NSTSM, realistic sensors + Kalman (one road)", time_runs(hosm_measured, true));
  print("skyhook, realistic sensors + Kalman (one road)", time_runs(skyhook_measured, true));
  print("RAISC, realistic sensors + Kalman (one road)", time_runs(raisc_measured, true));
  // What estimation costs in lanes (issue 13's goal: the estimator <= 30 %):
  // the same group, true states / the realistic sensors read directly / the
  // same sensors through the Kalman filter / through Levant's
  // differentiator, interleaved round by round (the
  // VM's speed drifts), each ratio against the true-state run of its round.
  {
    auto hosm_direct = hosm_measured, hosm_levant = hosm_measured;
    for (ScenarioConfig& c : hosm_direct) c.sensors.estimator = "direct";
    for (ScenarioConfig& c : hosm_levant) c.sensors.estimator = "levant";
    const auto road = scenario_road(hosm[0]);
    std::vector<double> direct_cost, kalman_cost, filter_cost, levant_cost, differentiator_cost;
    for (int round = 0; round < 5; ++round) {
      const double ideal = lanes_seconds(hosm, road), direct = lanes_seconds(hosm_direct, road),
                   kalman = lanes_seconds(hosm_measured, road), levant = lanes_seconds(hosm_levant, road);
      direct_cost.push_back(direct / ideal), kalman_cost.push_back(kalman / ideal), filter_cost.push_back(kalman / direct);
      levant_cost.push_back(levant / ideal), differentiator_cost.push_back(levant / direct);
    }
    std::printf("HOSM-NSTSM in lanes (one road), time against the true-state run:\n");
    print_cost("realistic sensors, read directly", direct_cost);
    print_cost("realistic sensors + Kalman", kalman_cost);
    print_cost("realistic sensors + Levant", levant_cost);
    print_cost("the Kalman filter against direct (same sensors)", filter_cost);
    print_cost("Levant against direct (same sensors)", differentiator_cost);
  }
  // The filter told of a delay and of a sensor's own rate (its held-back
  // readings, forward prediction and periodic gains in lanes; the sensor
  // banks lane by lane).
  auto hosm_timed = hosm_measured;
  for (ScenarioConfig& c : hosm_timed) c.sensors.stroke.delay_s = 1e-3, c.sensors.body_acc.sample_rate_hz = 1000;
  print("HOSM-NSTSM, sensors 1 ms late / 1 kHz + Kalman (one road)", time_runs(hosm_timed, true));

  // 4. The road table against a run.
  auto t0 = Clock::now();
  const auto road = scenario_road(hosm[0]);
  const double t_road = since(t0);
  t0 = Clock::now();
  auto one = prepare_run(hosm[0], std::nullopt, road);
  const SimResult r = simulate(one->setup);
  const double t_run = since(t0);
  std::printf("road table (make_road, %g s): %.4f s = %.0f %% of one scalar HOSM-NSTSM run (%.4f s, %s)\n", duration,
              t_road, 100.0 * t_road / t_run, t_run, to_string(r.status));

  // 5. The law alone in the widest groups (as line 3's runs with as many
  // scenarios), and exp / log per vector.
  {
    using W = simd::GroupVec;
    const HosmCoeffs<double> law = hosm_coeffs(HosmParams{}, VehicleParams{}, ActuatorParams{});
    std::array<const HosmCoeffs<double>*, simd::kGroupLanes> every{};
    every.fill(&law);
    const HosmCoeffs<W> cv = simd::gather<HosmCoeffs, W>(every);
    const std::size_t n = 4096;  // a run's range: strokes to 10 mm, rates to 0.2 m/s, forces to 300 N
    std::vector<W> x1(n), x2(n), fa(n), td(n);
    std::vector<Vec> pos(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int l = 0; l < simd::kGroupLanes; ++l) {
        const double k = static_cast<double>(i) + l;
        x1[i][l] = 0.01 * std::sin(0.1 * k), x2[i][l] = 0.2 * std::cos(0.07 * k);
        fa[i][l] = 300.0 * std::sin(0.03 * k), td[i][l] = 1e-3 * std::sin(0.2 * k);
        if (l < kLanes) pos[i][l] = 1e-3 + 0.3 * std::fabs(std::sin(0.37 * k));
      }
    const int reps = 100;
    W i1{}, i2{}, sum{};
    auto t = Clock::now();
    for (int r = 0; r < reps; ++r)
      for (std::size_t i = 0; i < n; ++i) {
        const HosmTermsT<W> tt = hosm_terms(cv, x1[i], x2[i], fa[i], td[i], i1, i2);
        hosm_integrate(cv, tt, 2e-4, i1, i2);
        sum += tt.u;
      }
    const double law_ns = since(t) / (reps * static_cast<double>(n) * simd::kGroupLanes) * 1e9 / 2.0;  // control every 2 steps
    Vec vsum{};
    auto per_vector = [&](auto f) {
      const auto t0 = Clock::now();
      for (int r = 0; r < reps; ++r)
        for (std::size_t i = 0; i < n; ++i) vsum += f(pos[i]);
      return since(t0) / (reps * static_cast<double>(n)) * 1e9;
    };
    const double exp_ns = per_vector([](Vec v) { return simd::exp(-3.0 * v); });
    const double log_ns = per_vector([](Vec v) { return simd::log(v); });
    // Eigen's packet exp and log (the other candidate), per kLanes
    // doubles: its widest packet for this build, as many as make a Vec.
    using Packet = Eigen::internal::packet_traits<double>::type;
    constexpr int kPer = static_cast<int>(sizeof(Vec) / sizeof(Packet));
    static_assert(kPer >= 1 && sizeof(Vec) % sizeof(Packet) == 0, "a Vec holds whole packets");
    auto eigen = [](Vec v, auto f) {
      Packet p[kPer];
      std::memcpy(p, &v, sizeof v);
      for (Packet& q : p) q = f(q);
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    const double eigen_exp_ns =
        per_vector([&](Vec v) { return eigen(-3.0 * v, [](Packet q) { return Eigen::internal::pexp(q); }); });
    const double eigen_log_ns = per_vector([&](Vec v) { return eigen(v, [](Packet q) { return Eigen::internal::plog(q); }); });
    const double step_ns = 1e9 / (hosm_one.steps / hosm_one.lanes_s);
    const bool finite = std::isfinite(sum[0] + sum[simd::kGroupLanes - 1] + i1[0] + i2[0] + vsum[0]);
    std::printf("HOSM-NSTSM law alone, groups of %d: %.1f ns a lane-step (%.0f %% of the closed loop's %.1f above); per vector "
                "exp %.1f ns, log %.1f ns (the law: 5 exp and 4 log a sample), Eigen's pexp %.1f ns, plog %.1f ns%s\n",
                simd::kGroupLanes, law_ns, 100.0 * law_ns / step_ns, step_ns, exp_ns, log_ns, eigen_exp_ns, eigen_log_ns,
                finite ? "" : " (non-finite!)");
  }

  // 6. The realistic sensors' normal draws (issue 13's sensor cost): a lane
  // group's NormalLanes against Boost's scalar draws from the same streams,
  // every draw checked equal.
  {
    using W = simd::GroupVec;
    constexpr int L = simd::kGroupLanes;
    std::array<Rng, L> streams = [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<Rng, L>{Rng(1000 + I)...};
    }(std::make_index_sequence<L>{});
    const long draws = std::max(100000L, static_cast<long>(duration * 200000.0));  // per lane, timed (summed)
    NormalLanes<W, L> lanes(streams);
    W acc{};
    auto t = Clock::now();
    for (long i = 0; i < draws; ++i) acc += lanes.next();
    const double lane_ns = since(t) / (static_cast<double>(draws) * L) * 1e9;
    double scalar_s = 0.0, scalar_acc = 0.0;
    for (int l = 0; l < L; ++l) {
      Rng rng = streams[static_cast<std::size_t>(l)];
      boost::random::normal_distribution<double> normal;
      t = Clock::now();
      for (long i = 0; i < draws; ++i) scalar_acc += normal(rng);
      scalar_s += since(t);
    }
    // The first 20 000 draws of every lane, each equal to Boost's.
    bool same = std::isfinite(acc[0] + scalar_acc);
    NormalLanes<W, L> check(streams);
    std::array<Rng, L> ref = streams;
    for (int i = 0; i < 20000 && same; ++i) {
      const W z = check.next();
      for (int l = 0; l < L; ++l) same = same && z[l] == boost::random::normal_distribution<double>{}(ref[static_cast<std::size_t>(l)]);
    }
    const double scalar_ns = scalar_s / (static_cast<double>(draws) * L) * 1e9;
    std::printf("normal draws (the sensors' noise), groups of %d: %.2f ns a lane-draw in lanes, %.2f ns a draw of Boost's "
                "scalar ziggurat (%.2fx)%s\n",
                L, lane_ns, scalar_ns, scalar_ns / lane_ns, same ? ", every draw equal" : " (DRAWS DIFFER!)");
    if (!same) return 1;
  }
  return 0;
}
