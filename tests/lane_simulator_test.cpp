// The lane simulator (issue 18) against the scalar simulator: every lane
// must give its scenario's scalar result (the issue asks 1e-12 relative in
// every metric; the design gives identical bits, which is what is checked),
// whatever the controller, the road class, the lane it lands in or what its
// neighbours do. Also the lanes' exp and log against the C library.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/control/hosm_nstsm.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/random/normal_lanes.hpp"
#include "core/sensor/sensor_lanes.hpp"
#include "core/control/ann.hpp"
#include "core/simd/lanes.hpp"

#include "core/control/controller_registry.hpp"

using namespace raisc;

namespace {

double ulps(double a, double ref) {
  if (a == ref) return 0.0;
  const double gap = std::nextafter(std::fabs(ref), INFINITY) - std::fabs(ref);
  return std::fabs(a - ref) / gap;
}

/// Every field of two results equal bit for bit (metrics by their bytes).
void check_same(const SimResult& lane, const SimResult& scalar) {
  CHECK(to_string(lane.status) == std::string(to_string(scalar.status)));
  CHECK(lane.message == scalar.message);
  CHECK(lane.steps == scalar.steps);
  CHECK(lane.t_end == scalar.t_end);
  CHECK(lane.metrics == scalar.metrics);  // every field, exactly
  CHECK(lane.metrics.rms_body_acc == scalar.metrics.rms_body_acc);
  CHECK(lane.metrics.max_tire_load_ratio == scalar.metrics.max_tire_load_ratio);
  CHECK(lane.metrics.constraints_ok == scalar.metrics.constraints_ok);
}

/// Runs the configurations in lanes and one by one; every result must match.
int compare(const std::vector<ScenarioConfig>& cfgs, const std::vector<std::optional<DesignModel>>& designs = {}) {
  std::vector<std::unique_ptr<PreparedRun>> runs;
  for (std::size_t i = 0; i < cfgs.size(); ++i)
    runs.push_back(prepare_run(cfgs[i], designs.empty() ? std::nullopt : designs[i]));
  run_prepared(runs);
  int diverged = 0;
  for (std::size_t i = 0; i < cfgs.size(); ++i) {
    const ScenarioRun scalar = run_scenario(cfgs[i], nullptr, designs.empty() ? std::nullopt : designs[i]);
    INFO(cfgs[i].controller.type << " on " << cfgs[i].road.road_class << ", run " << i << ": "
                                 << scalar.result.message);
    check_same(runs[i]->run.result, scalar.result);
    diverged += scalar.result.status != SimStatus::ok;
  }
  return diverged;
}

ScenarioConfig base(const std::string& controller, const std::string& road_class, std::uint64_t seed) {
  ScenarioConfig c;
  c.controller.type = controller;
  c.road.road_class = road_class;
  c.simulation.duration = 2.0;
  c.simulation.settle_time = 0.5;
  c.simulation.seed = seed;
  // A design of the whole car (car_lqr) runs on the full car.
  if (controller_kind(controller).whole_car) c.vehicle.layout = VehicleLayout::full;
  if (controller == "raisc") {
    c.controller.raisc.database = std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml";
    c.controller.raisc.classifier = std::string(RAISC_SOURCE_DIR) + "/results/paper/classifier_iso_psd.yaml";
    c.simulation.duration = 4.0;  // past the first classifier frame
  }
  return c;
}

}  // namespace

TEST_CASE("lanes: exp and log within 2 ulp of the C library, the same bits in a lane and a scalar", "[lanes]") {
  using simd::Vec;
  std::mt19937_64 rng(7);
  double worst_exp = 0, worst_log = 0;
  long differ = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::uniform_real_distribution<double>(i % 2 ? -30.0 : -700.0, i % 2 ? 30.0 : 700.0)(rng);
    const double y = std::exp(std::uniform_real_distribution<double>(-700.0, 700.0)(rng));
    worst_exp = std::max(worst_exp, ulps(simd::exp(x), std::exp(x)));
    worst_log = std::max(worst_log, ulps(simd::log(y), std::log(y)));
    Vec vx = simd::broadcast(x, Vec{}), vy = simd::broadcast(y, Vec{});
    vx[simd::kLanes - 1] = -x;
    const Vec ex = simd::exp(vx), ly = simd::log(vy);
    differ += ex[0] != simd::exp(x) || ex[simd::kLanes - 1] != simd::exp(-x) || ly[0] != simd::log(y);
  }
  INFO("largest error: exp " << worst_exp << " ulp, log " << worst_log << " ulp");
  CHECK(worst_exp <= 2.0);
  CHECK(worst_log <= 2.0);
  CHECK(differ == 0);
  // The edges: overflow, underflow, zero, negative, NaN, subnormal input.
  CHECK(std::isinf(simd::exp(710.0)));
  CHECK(simd::exp(-720.0) == 0.0);
  CHECK(ulps(simd::exp(709.7), std::exp(709.7)) <= 2.0);
  CHECK(std::isinf(simd::log(0.0)));
  CHECK(simd::log(0.0) < 0.0);
  CHECK(std::isnan(simd::log(-1.0)));
  CHECK(std::isnan(simd::exp(NAN)));
  CHECK(ulps(simd::log(4.9e-324), std::log(4.9e-324)) <= 2.0);
  CHECK(ulps(simd::log(1e-310), std::log(1e-310)) <= 2.0);
}

TEST_CASE("lanes: tanh within 2 ulp of the C library, the same bits in a lane and a scalar", "[lanes]") {
  using simd::Vec;
  std::mt19937_64 rng(11);
  double worst = 0, worst_small = 0;
  long differ = 0;
  for (int i = 0; i < 400000; ++i) {
    // Magnitudes 1e-8..50 log-uniform (both branches, the cut at 0.625 and
    // the saturation), either sign.
    const double m = std::exp(std::uniform_real_distribution<double>(std::log(1e-8), std::log(50.0))(rng));
    const double x = i % 2 ? m : -m;
    const double e = ulps(simd::tanh(x), std::tanh(x));
    worst = std::max(worst, e);
    if (m < 0.625) worst_small = std::max(worst_small, e);
    Vec v = simd::broadcast(x, Vec{});
    v[simd::kLanes - 1] = 0.7 * x;
    const Vec t = simd::tanh(v);
    differ += t[0] != simd::tanh(x) || t[simd::kLanes - 1] != simd::tanh(0.7 * x);
  }
  // Near the cut between the branches, lane by lane.
  for (double x = 0.6; x < 0.65; x += 1e-6) worst = std::max(worst, ulps(simd::tanh(x), std::tanh(x)));
  INFO("largest error: " << worst << " ulp (" << worst_small << " below 0.625)");
  CHECK(worst <= 2.0);
  CHECK(differ == 0);
  CHECK(simd::tanh(25.0) == 1.0);
  CHECK(simd::tanh(-1e300) == -1.0);
  CHECK(simd::tanh(INFINITY) == 1.0);
  CHECK(std::signbit(simd::tanh(-0.0)));
  CHECK(simd::tanh(0.0) == 0.0);
  CHECK(std::isnan(simd::tanh(NAN)));
  CHECK(simd::tanh(1e-300) == 1e-300);
}

TEST_CASE("lanes: round_half_away and copysign give std::round's and std::copysign's bits", "[lanes]") {
  using simd::PairVec;
  using simd::Vec;
  std::mt19937_64 rng(11);
  long differ = 0, signs = 0;
  for (int i = 0; i < 100000; ++i) {
    Vec x{};
    for (int l = 0; l < simd::kLanes; ++l) {
      // Halves, their neighbours, zeros of both signs and random magnitudes 2^-20..2^60.
      const double k = std::uniform_int_distribution<int>(-5000, 5000)(rng) + 0.5;
      const double m = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng),
                                  std::uniform_int_distribution<int>(-20, 60)(rng));
      const double pick[5] = {k, std::nextafter(k, 0.0), std::nextafter(k, 1e9), (i + l) % 2 ? -0.0 : 0.0, m};
      x[l] = pick[(i + l) % 5];
    }
    const Vec r = simd::round_half_away(x), c = simd::copysign(Vec{} + 1.5, x);
    for (int l = 0; l < simd::kLanes; ++l) {
      differ += std::bit_cast<std::uint64_t>(r[l]) != std::bit_cast<std::uint64_t>(std::round(x[l]));
      signs += std::bit_cast<std::uint64_t>(c[l]) != std::bit_cast<std::uint64_t>(std::copysign(1.5, x[l]));
    }
    const PairVec p{x, -x}, rp = simd::round_half_away(p);
    for (int l = 0; l < simd::kPairLanes; ++l)
      differ += std::bit_cast<std::uint64_t>(rp[l]) != std::bit_cast<std::uint64_t>(std::round(p[l]));
    const simd::TripleVec t{-x, p}, rt = simd::round_half_away(t);
    for (int l = 0; l < simd::kTripleLanes; ++l)
      differ += std::bit_cast<std::uint64_t>(rt[l]) != std::bit_cast<std::uint64_t>(std::round(t[l]));
  }
  CHECK(differ == 0);
  CHECK(signs == 0);
}

TEST_CASE("lanes: NormalLanes draws Boost's ziggurat normals of each lane's own stream", "[lanes]") {
  auto check = [](auto w) {
    using W = decltype(w);
    constexpr int L = static_cast<int>(sizeof(W) / sizeof(double));
    std::array<Rng, L> streams = [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<Rng, L>{Rng(derive_seed(17, "lane", I))...};
    }(std::make_index_sequence<L>{});
    auto reference = streams;
    NormalLanes<W, L> lanes(streams);
    long differ = 0, tails = 0;
    for (int k = 0; k < 100000; ++k) {
      const W z = lanes.next();
      for (int l = 0; l < L; ++l) {
        const double r = boost::random::normal_distribution<double>{}(reference[static_cast<std::size_t>(l)]);
        differ += std::bit_cast<std::uint64_t>(r) != std::bit_cast<std::uint64_t>(z[l]);
        tails += std::abs(r) > 3.4426198558966521214;  // past the ziggurat's first layer: Boost's tail
      }
    }
    CHECK(differ == 0);
    CHECK(tails > 0);  // the rejection paths were exercised
  };
  check(simd::Vec{});
  check(simd::PairVec{});
  check(simd::TripleVec{});
  // A bank hands its stream over only before it has drawn.
  SensorSuite s;
  s.suite = "realistic";
  SensorBank bank(s, 2e-4, 2e-4, 9);
  CHECK(bank.normal_stream().state() == Rng(9).state());
  bank.sample(Measurement{});
  CHECK_THROWS_AS(bank.normal_stream(), std::logic_error);
}

TEST_CASE("lanes: the sensors in lanes give each lane's SensorBank readings bit for bit", "[lanes]") {
  // A pair group, then a triple (a vector and a pair).
  auto check = [](auto w) {
    using W = decltype(w);
    constexpr int L = simd::kWidth<W>;
    const double T = 2e-4;
    // Plain channels, delayed ones, ones at their own rates, and both.
    for (int timing = 0; timing < 4; ++timing) {
      SensorSuite s;
      s.suite = "realistic";
      s.wheel_acc.fitted = false;     // a channel not fitted: 0, no draws
      s.stroke.bandwidth_hz = 0.0;    // no filter on one channel
      s.load_pressure.quantisation = 0.0;
      if (timing & 1) s.stroke.delay_s = 4e-4, s.body_acc.delay_s = 2e-4;
      if (timing & 2) s.body_acc.sample_rate_hz = 1000, s.load_pressure.sample_rate_hz = 2500;
      INFO("timing " << timing);
      std::vector<std::unique_ptr<SensorBank>> scalar, lanes;
      std::array<SensorBank*, L> banks{};
      std::array<const SensorSuite*, L> suites{};
      W area{};
      for (int l = 0; l < L; ++l) {
        scalar.push_back(std::make_unique<SensorBank>(s, T, 2e-4 + 1e-5 * l, 100 + l));
        lanes.push_back(std::make_unique<SensorBank>(s, T, 2e-4 + 1e-5 * l, 100 + l));
        banks[static_cast<std::size_t>(l)] = lanes.back().get();
        suites[static_cast<std::size_t>(l)] = &s;
        area[l] = 2e-4 + 1e-5 * l;
      }
      REQUIRE(SensorLanes<W, L>::applies(suites, banks));
      SensorLanes<W, L> sl(s, T, area, banks);
      std::array<bool, L> live{};
      live.fill(true);
      std::mt19937_64 rng(3);
      std::normal_distribution<double> n;
      long differ = 0, held = 0;
      double last_body = 0.0;
      for (int k = 0; k < 5000; ++k) {
        if (k == 2500) live[L - 1] = false;  // a finished lane: its readings are not read, the others keep their streams
        W ba{}, wa{}, st{}, f{};
        std::vector<SensorReadings> ref(L);
        for (int l = 0; l < L; ++l) {
          Measurement m;
          m.body_acc = ba[l] = 3 * n(rng);
          m.wheel_acc = wa[l] = 30 * n(rng);
          m.stroke = st[l] = 0.02 * n(rng);
          m.force = f[l] = 800 * n(rng);
          if (live[static_cast<std::size_t>(l)]) ref[static_cast<std::size_t>(l)] = scalar[static_cast<std::size_t>(l)]->sample(m);
        }
        W out[4];
        sl.sample(ba, wa, st, f, out);
        for (int l = 0; l < L; ++l) {
          if (!live[static_cast<std::size_t>(l)]) continue;
          const SensorReadings& r = ref[static_cast<std::size_t>(l)];
          differ += r.body_acc != out[0][l] || r.wheel_acc != out[1][l] || r.stroke != out[2][l] || r.force != out[3][l];
        }
        held += k > 0 && out[0][0] == last_body;
        last_body = out[0][0];
      }
      CHECK(differ == 0);
      INFO(held << " body readings held");
      if (timing & 2) CHECK(held > 3900);  // at 1 kHz four of five (3999 of the 4999)
      else CHECK(held < 100);
    }
    // Lanes whose channels differ, or a lane without a bank, are not run here.
    SensorSuite s;
    s.suite = "realistic";
    std::array<const SensorSuite*, L> suites{};
    suites.fill(&s);
    std::vector<std::unique_ptr<SensorBank>> own;
    std::array<SensorBank*, L> banks{};
    for (int l = 0; l < L; ++l) {
      own.push_back(std::make_unique<SensorBank>(s, T, 2e-4, 1 + l));
      banks[static_cast<std::size_t>(l)] = own.back().get();
    }
    REQUIRE(SensorLanes<W, L>::applies(suites, banks));
    SensorSuite other = s;
    other.stroke.noise *= 2;
    suites[L - 1] = &other;
    CHECK_FALSE(SensorLanes<W, L>::applies(suites, banks));
    suites[L - 1] = &s;
    banks[2] = nullptr;
    CHECK_FALSE(SensorLanes<W, L>::applies(suites, banks));
  };
  check(simd::PairVec{});
  check(simd::TripleVec{});
}

TEST_CASE("lane simulator: every registered controller on every road class gives the scalar run's bits", "[lanes]") {
  int diverged = 0, runs = 0;
  for (const std::string& controller : controller_types()) {  // every registered design
    for (const char rc : std::string("ABCDEFGH")) {
      std::vector<ScenarioConfig> cfgs;
      // Classes A-C: 3 kLanes + 3 runs (a triple group and a padded vector
      // of 3 where groups have three vectors; else a full pair and a pair
      // of kLanes + 3); D: 2 kLanes + 1 (a triple whose third vector holds
      // one live lane, or a full pair and a run alone); E-H: a pair group whose
      // second vector is mostly dead (kLanes + 2, kLanes + 3). The hosm lanes
      // carry different gains, as a swarm's particles do.
      const int n = controller == "raisc" ? 2
                    : rc <= 'C'          ? simd::kTripleLanes + 3
                    : rc == 'D'          ? simd::kPairLanes + 1
                    : rc <= 'F'          ? simd::kLanes + 2
                                         : simd::kLanes + 3;
      for (int k = 0; k < n; ++k) {
        ScenarioConfig c = base(controller, std::string(1, rc), 11 + static_cast<std::uint64_t>(k % 3));
        if (controller == "hosm") {
          c.controller.hosm.kappa1 = 100.0 + 150.0 * (k % 6);
          c.controller.hosm.beta1 = 5.0 + 7.0 * (k % 6);
        }
        if (controller == "ann") {  // the body-velocity weight and a second hidden unit's
          c.controller.ann.w[2] = 0.3 + 0.1 * (k % 6);
          c.controller.ann.w[5] = -1.0 + 0.4 * (k % 5);
          c.controller.ann.w[AnnParams::kHidden * AnnParams::kInputs + AnnParams::kHidden + 1] = 1.5;
        }
        if (controller == "hybrid") {
          c.controller.hybrid.gain = 1000.0 + 500.0 * (k % 6);
          c.controller.hybrid.alpha = 0.1 + 0.2 * (k % 5);
        }
        cfgs.push_back(c);
      }
      diverged += compare(cfgs);
      runs += n;
    }
  }
  INFO(diverged << " of " << runs << " runs diverged");
  CHECK(diverged < runs);
}

TEST_CASE("lane simulator: a diverging lane is masked, its neighbours and its own result are the scalar ones", "[lanes]") {
  // dt = 2 ms: stable for the nominal car, unstable (RK4) for a much stiffer
  // tyre or hydraulic mode, which lanes 1 and 2 carry.
  // With 2 kLanes scenarios (one pair group) lane kLanes + 2, in the second
  // vector, diverges as well; with 3 kLanes (a triple group) also lane
  // 2 kLanes + 2, in the third. Lanes past the group are left out (with 2
  // lanes a vector, lane 2 is the second vector's and 4 the third's).
  const std::pair<int, double> stiff[] = {{1, 1000.0}, {2, 500.0}, {simd::kLanes + 2, 700.0}, {simd::kPairLanes + 2, 600.0}};
  for (const int lanes : {simd::kLanes, simd::kPairLanes, simd::kTripleLanes})
  for (const std::string controller : {"hosm", "skyhook", "passive"}) {
    std::vector<ScenarioConfig> cfgs;
    for (int k = 0; k < lanes; ++k) {
      ScenarioConfig c = base(controller, k == 3 ? "H" : "B", 3);
      c.simulation.dt = c.simulation.control_period = 2e-3;
      cfgs.push_back(c);
    }
    int diverging = 0;
    for (const auto& [lane, factor] : stiff)
      if (lane < lanes) cfgs[static_cast<std::size_t>(lane)].vehicle.tire_stiffness *= factor, ++diverging;
    std::vector<std::unique_ptr<PreparedRun>> runs;
    for (const auto& c : cfgs) runs.push_back(prepare_run(c, DesignModel{ScenarioConfig{}.vehicle, c.actuator}));
    run_prepared(runs);
    int bad = 0;
    for (std::size_t i = 0; i < cfgs.size(); ++i) {
      const ScenarioRun scalar = run_scenario(cfgs[i], nullptr, DesignModel{ScenarioConfig{}.vehicle, cfgs[i].actuator});
      INFO(controller << " lane " << i << ": " << scalar.result.message);
      check_same(runs[i]->run.result, scalar.result);
      bad += scalar.result.status != SimStatus::ok;
    }
    INFO(controller << ", " << lanes << " lanes");
    CHECK(bad == diverging);
    CHECK(diverging >= (lanes > simd::kPairLanes ? 3 : lanes > simd::kLanes ? 2 : 1));  // one a vector at least
    if (lanes > 2) CHECK(runs[1]->run.result.t_end != runs[2]->run.result.t_end);  // masked at different steps
    CHECK(runs[0]->run.result.status == SimStatus::ok);
  }
}

TEST_CASE("lane simulator: RAISC's law in lanes switches each lane's gain set when its classifier does", "[lanes]") {
  // A road of class A, then E (its class maps to set C), so that every
  // lane's classifier switches sets during the run; lanes of different
  // seeds and speeds switch at different samples. The trace of each scalar
  // run shows the switch happened in the runs compared.
  std::vector<ScenarioConfig> cfgs;
  for (int k = 0; k < simd::kLanes + 3; ++k) {
    ScenarioConfig c = base("raisc", "B", 40 + static_cast<std::uint64_t>(k));
    c.road.type = "sequence";
    c.road.sequence = {{"A", 3.0}, {"E", 3.0}};
    c.road.speed_kmh = 30.0 + 5.0 * k;
    c.simulation.duration = 6.0;
    cfgs.push_back(c);
  }
  CHECK(compare(cfgs) == 0);
  for (std::size_t i = 0; i < cfgs.size(); i += 4) {
    Trace tr;
    run_scenario(cfgs[i], &tr);
    std::set<int> modes;
    for (const auto& row : tr.rows) modes.insert(row.controller_mode);
    INFO("run " << i);
    CHECK(modes.size() >= 2);
  }
}

TEST_CASE("lane simulator: RAISC's law in lanes on measured states, its classifiers on the measured accelerations",
          "[lanes]") {
  // The A-then-E road, every lane at one speed (the filters then share one
  // recursion: filters and sensors in lanes), then with every third lane's
  // stroke delayed (each lane's own filter and bank), through direct and
  // Levant, and on the ideal suite with stroke noise on every other lane.
  auto raisc_cfg = [](int k, const std::string& suite, const std::string& estimator) {
    ScenarioConfig c = base("raisc", "B", 70 + static_cast<std::uint64_t>(k));
    c.road.type = "sequence";
    c.road.sequence = {{"A", 3.0}, {"E", 3.0}};
    c.road.speed_kmh = 40.0;
    c.simulation.duration = 6.0;
    c.sensors.suite = suite;
    c.sensors.estimator = estimator;
    return c;
  };
  std::vector<ScenarioConfig> kalman, delayed, direct, levant, noisy;
  for (int k = 0; k < simd::kPairLanes + 3; ++k) {
    // A wheel accelerometer noisy enough (50 m/s^2) to mislead the
    // classifier: the sets its readings choose are not those of a quiet one
    // (checked below), so lanes that fed it anything but the readings differ.
    kalman.push_back(raisc_cfg(k, "realistic", "kalman"));
    kalman.back().sensors.wheel_acc.noise = 50.0;
    delayed.push_back(raisc_cfg(k, "realistic", "kalman"));
    if (k % 3 == 0) delayed.back().sensors.stroke.delay_s = 4e-4;
  }
  for (int k = 0; k < simd::kLanes + 1; ++k) {
    direct.push_back(raisc_cfg(k, "realistic", "direct"));
    levant.push_back(raisc_cfg(k, "realistic", "levant"));
    noisy.push_back(raisc_cfg(k, "ideal", "kalman"));
    if (k % 2) noisy.back().sensor.stroke_noise = 1e-5;
  }
  for (const auto* cfgs : {&kalman, &delayed, &direct, &levant, &noisy}) compare(*cfgs);
  // The measured classifier switches sets in the runs compared, and not as
  // it does on a quiet wheel accelerometer.
  auto modes = [](const ScenarioConfig& c) {
    Trace tr;
    run_scenario(c, &tr);
    std::vector<int> m;
    for (const auto& row : tr.rows) m.push_back(row.controller_mode);
    return m;
  };
  ScenarioConfig quiet = kalman[0];
  quiet.sensors.wheel_acc.noise = SensorSuite{}.wheel_acc.noise;
  const std::vector<int> loud = modes(kalman[0]);
  CHECK(std::set<int>(loud.begin(), loud.end()).size() >= 2);
  CHECK(loud != modes(quiet));
}

TEST_CASE("lane simulator: each lane's step observer sees simulate()'s calls, and none after its lane diverges", "[lanes]") {
  // A pair group (2 kLanes) and one more run (alone: the scalar path) on a
  // road of two classes, so that the label changes; lane 1's tyre 1e6 times
  // stiffer (its RK4 diverges at dt = 1e-4 s); lane 2 without an observer.
  struct Call {
    double t, ab, aw;
    char cls;
    bool operator==(const Call& o) const {
      return std::bit_cast<std::uint64_t>(t) == std::bit_cast<std::uint64_t>(o.t) &&
             std::bit_cast<std::uint64_t>(ab) == std::bit_cast<std::uint64_t>(o.ab) &&
             std::bit_cast<std::uint64_t>(aw) == std::bit_cast<std::uint64_t>(o.aw) && cls == o.cls;
    }
  };
  for (const std::string controller : {"hosm", "raisc", "passive"}) {
    const int n = controller == "raisc" ? 3 : simd::kPairLanes + 1;
    std::vector<ScenarioConfig> cfgs;
    for (int k = 0; k < n; ++k) {
      ScenarioConfig c = base(controller, "B", 20 + static_cast<std::uint64_t>(k));
      c.road.type = "sequence";
      c.road.sequence = {{"A", 0.5 * c.simulation.duration}, {k % 2 ? "D" : "C", 0.5 * c.simulation.duration}};
      if (controller == "hosm") c.controller.hosm.kappa1 = 100.0 + 50.0 * k;
      cfgs.push_back(c);
    }
    cfgs[1].vehicle.tire_stiffness *= 1e6;
    const DesignModel design{ScenarioConfig{}.vehicle, ScenarioConfig{}.actuator};
    std::vector<std::vector<Call>> lanes(cfgs.size());
    std::vector<std::unique_ptr<PreparedRun>> runs;
    for (std::size_t i = 0; i < cfgs.size(); ++i) {
      runs.push_back(prepare_run(cfgs[i], design));
      if (i != 2)
        runs.back()->setup.on_step = [&lanes, i](double t, double ab, double aw, char cls) {
          lanes[i].push_back({t, ab, aw, cls});
        };
    }
    run_prepared(runs);
    for (std::size_t i = 0; i < cfgs.size(); ++i) {
      std::vector<Call> scalar;
      const ScenarioRun r = run_scenario(cfgs[i], nullptr, design, [&](double t, double ab, double aw, char cls) {
        scalar.push_back({t, ab, aw, cls});
      });
      INFO(controller << " run " << i << ": " << r.result.message);
      check_same(runs[i]->run.result, r.result);
      if (i == 2) {
        CHECK(lanes[i].empty());
        continue;
      }
      CHECK(lanes[i].size() == scalar.size());
      CHECK(lanes[i] == scalar);
      CHECK(scalar.size() == static_cast<std::size_t>(r.result.steps + (r.result.status == SimStatus::ok ? 1 : 0)));
      if (i == 0) {  // both classes seen
        CHECK(scalar.front().cls == 'A');
        CHECK(scalar.back().cls == 'C');
      }
    }
    CHECK(runs[1]->run.result.status == SimStatus::diverged);
    CHECK(runs[1]->run.result.steps < runs[0]->run.result.steps);
  }
}

TEST_CASE("lane simulator: sensor noise, realistic sensors and the estimators, plant scatter", "[lanes]") {
  for (const std::string estimator : {"direct", "kalman", "levant"}) {
    std::vector<ScenarioConfig> cfgs;
    for (int k = 0; k < simd::kLanes + 1; ++k) {
      ScenarioConfig c = base(k % 2 ? "hosm" : (estimator == "kalman" ? "skyhook" : "hosm"), "C", 5 + static_cast<std::uint64_t>(k));
      c.sensors.suite = "realistic";
      c.sensors.estimator = estimator;
      if (estimator != "kalman" && k % 2) c.sensors.stroke.delay_s = 6e-4;  // direct and Levant told of it
      if (estimator != "kalman" && k % 3 == 0) c.sensors.stroke.sample_rate_hz = 1000;
      cfgs.push_back(c);
    }
    compare(cfgs);
  }
  // Skyhook's and LQR's state feedback, I-HOSM's, HOSM-NSTSM's and the ANN's law in lanes on measured channels: every
  // lane of a group the same design (a pair group, then a vector group).
  // Without a delay the filters are plain and of one recursion: they run in
  // lanes too (skyhook's groups have delayed lanes: each lane's own filter).
  for (const std::string controller : {"skyhook", "lqr", "ihosm", "hosm", "ann"}) {
    std::vector<ScenarioConfig> cfgs;
    for (int k = 0; k < simd::kPairLanes + 3; ++k) {
      ScenarioConfig c = base(controller, "C", 61 + static_cast<std::uint64_t>(k));
      c.sensors.suite = "realistic";
      c.sensors.estimator = "kalman";  // direct and levant cannot give the velocities
      if (controller == "skyhook" && k % 3 == 0) c.sensors.stroke.delay_s = 4e-4;
      if (controller == "skyhook") c.controller.skyhook.c_sky = 1000.0 + 250.0 * k;
      cfgs.push_back(c);
    }
    compare(cfgs);
  }
  // Every lane's suite the same, with delays and sensors at their own rates:
  // the filters (their phases, held-back readings and forward prediction)
  // in lanes, each lane's sensor bank its own.
  for (const std::string controller : {"hosm", "skyhook", "raisc"}) {
    for (int timing = 0; timing < 3; ++timing) {
      std::vector<ScenarioConfig> cfgs;
      for (int k = 0; k < simd::kPairLanes + 1; ++k) {
        ScenarioConfig c = base(controller, "B", 91 + static_cast<std::uint64_t>(k));
        c.sensors.suite = "realistic";
        c.sensors.estimator = "kalman";
        if (timing != 1) c.sensors.stroke.delay_s = 6e-4, c.sensors.body_acc.delay_s = 2e-4;
        if (timing != 0) c.sensors.body_acc.sample_rate_hz = 1000, c.sensors.load_pressure.sample_rate_hz = 2500;
        cfgs.push_back(c);
      }
      INFO(controller << ", timing " << timing);
      compare(cfgs);
    }
  }
  // `direct` and `levant` in lanes where every lane's suite is the same
  // (the readings as they are, the stroke differenced in lanes:
  // StrokeDifference; Levant's differentiators, each lane's L its own:
  // levant_update, levant_carry), plain and with the stroke late and at its
  // own rate (a fresh reading every 5th sample), in a vector, a pair with
  // one live lane in its second vector and the widest group.
  for (const std::string estimator : {"direct", "levant"})
    for (const std::string controller : {"hosm", "raisc"})
      for (int timing = 0; timing < 2; ++timing)
        for (const int count : {simd::kLanes, simd::kLanes + 1, simd::kGroupLanes}) {
          std::vector<ScenarioConfig> cfgs;
          for (int k = 0; k < count; ++k) {
            ScenarioConfig c = base(controller, k % 2 ? "C" : "B", 131 + static_cast<std::uint64_t>(k));
            c.sensors.suite = "realistic";
            c.sensors.estimator = estimator;
            c.sensors.levant.lipschitz = 2e3 + 500.0 * k;
            if (timing == 1) c.sensors.stroke.delay_s = 6e-4, c.sensors.stroke.sample_rate_hz = 1000;
            cfgs.push_back(c);
          }
          INFO(controller << " " << estimator << ", timing " << timing << ", " << count << " runs");
          compare(cfgs);
        }
  {  // the filter told of a transport delay and of the sensors' own rates (periodic gains)
    std::vector<ScenarioConfig> cfgs;
    for (int k = 0; k < simd::kLanes + 1; ++k) {
      ScenarioConfig c = base(k % 2 ? "hosm" : "skyhook", "B", 41 + static_cast<std::uint64_t>(k));
      c.sensors.suite = "realistic";
      c.sensors.estimator = "kalman";
      c.sensors.stroke.delay_s = 6e-4;
      c.sensors.body_acc.sample_rate_hz = 1000;
      c.sensors.load_pressure.sample_rate_hz = 2500;
      cfgs.push_back(c);
    }
    compare(cfgs);
  }
  std::vector<ScenarioConfig> noisy;
  std::vector<std::optional<DesignModel>> designs;
  for (int k = 0; k < simd::kLanes; ++k) {
    ScenarioConfig c = base("hosm", "A", 21 + static_cast<std::uint64_t>(k));
    if (k % 2) c.sensor.stroke_noise = 1e-5;
    designs.push_back(DesignModel{c.vehicle, c.actuator});
    c.vehicle.sprung_mass *= 0.9 + 0.05 * k;  // the plant scattered, the design nominal
    noisy.push_back(c);
  }
  compare(noisy, designs);
}
