#include "core/scenario/closed_loop.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "core/config/config_error.hpp"
#include "core/estimation/estimator.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/scenario/quarter_car_plant.hpp"
#include "core/sensor/sensor_lanes.hpp"
#include "core/signal/wk_weighting.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

using simd::kLanes;
using simd::kPairLanes;
using simd::PairVec;
using simd::Vec;
using simd::gather;
using simd::kWidth;
using simd::lane_of;
using simd::set_lane;

int lane_count() { return simd::kGroupLanes; }

namespace {

/// One group of up to simd::kGroupLanes setups (lanes past `count` repeat
/// lane 0 and start dead); one alone runs as a double, up to kLanes as one
/// Vec, up to 2 kLanes as a PairVec, more as a TripleVec. trace[l]: lane l's
/// trace, or nullptr.
struct Group {
  std::array<const SimulationSetup*, simd::kGroupLanes> su{};
  std::array<Trace*, simd::kGroupLanes> trace{};
  int count = 0;
};

/// Whether every lane's controller reads the true state (the ideal,
/// noiseless suite): then the measurement is the lanes' state itself.
bool true_state(const Group& g, int lanes) {
  for (int l = 0; l < lanes; ++l)
    if (!g.su[static_cast<std::size_t>(l)]->sensors.ideal() || !g.su[static_cast<std::size_t>(l)]->sensor.noiseless())
      return false;
  return true;
}

/// The group's runs with W = double (one run), Vec (kLanes), PairVec (2
/// kLanes) or TripleVec (3 kLanes).
template <class Plant, bool kActuator, class W>
void run_group(const Group& g, std::vector<SimResult>& out, const std::vector<std::size_t>& index) {
  using simd::lane;
  using simd::set;
  constexpr int L = kWidth<W>;
  const SimulationSetup& first = *g.su[0];
  const SimulationParams& sp = first.sim;
  const long nsteps = sp.steps();
  const long every = sp.control_every();
  const double h = sp.dt;
  const long settle_step = std::lround(std::ceil(sp.settle_time / h - 1e-9));

  // The road of each lane on the RK4 stage grid (t, t + h/2, t + h for every
  // step). A run alone samples its road as it goes; in a group, one table
  // per distinct road, in the order of their first lanes, and each lane's
  // index into them.
  std::optional<RoadSampler> alone;
  if constexpr (L == 1) alone.emplace(*first.road, 0.5 * h);
  std::vector<std::pair<const RoadSignal*, std::vector<double>>> tables;
  std::array<const double*, L> xf_tab{};
  W road_of{};
  if constexpr (L > 1)
    for (std::size_t l = 0; l < L; ++l) {
      std::size_t r = 0;
      while (r < tables.size() && tables[r].first != g.su[l]->road) ++r;
      if (r == tables.size()) {
        const RoadSampler xf(*g.su[l]->road, 0.5 * h);
        std::vector<double> t(static_cast<std::size_t>(2 * nsteps + 3));
        for (long k = 0; k < 2 * nsteps + 3; ++k) t[static_cast<std::size_t>(k)] = xf(k);
        tables.emplace_back(g.su[l]->road, std::move(t));  // a moved table keeps its buffer
      }
      xf_tab[l] = tables[r].second.data();
      set(road_of, static_cast<int>(l), static_cast<double>(r));
    }
  // Lanes on one road realisation (particles of a swarm) read it once; on a
  // few (a group of a robust tuning's batch straddles two realisations),
  // one broadcast each, chosen per lane by a mask; on more, lane by lane.
  constexpr int kFewRoads = 4;
  const int roads = static_cast<int>(tables.size());
  std::array<const double*, kFewRoads> few{};
  std::array<decltype(road_of == 0.0), kFewRoads> on_road{};
  for (int r = 0; r < std::min(roads, kFewRoads); ++r) {
    few[static_cast<std::size_t>(r)] = tables[static_cast<std::size_t>(r)].second.data();
    on_road[static_cast<std::size_t>(r)] = road_of == static_cast<double>(r);
  }
  auto road = [&](long k) {
    if constexpr (L == 1) {
      return (*alone)(k);
    } else {
      if (roads == 1) return simd::broadcast(few[0][k], W{});
      if (roads <= kFewRoads) {
        W v = simd::broadcast(few[0][k], W{});
        for (int r = 1; r < roads; ++r)
          v = simd::select(on_road[static_cast<std::size_t>(r)], simd::broadcast(few[static_cast<std::size_t>(r)][k], W{}), v);
        return v;
      }
      W v;
      for (int l = 0; l < L; ++l) set(v, l, xf_tab[static_cast<std::size_t>(l)][k]);
      return v;
    }
  };

  using Coeffs = typename Plant::template Coeffs<double>;
  std::array<const Coeffs*, L> pc{};
  W umax{};
  for (int l = 0; l < L; ++l) {
    pc[static_cast<std::size_t>(l)] = &Plant::coeffs(*g.su[static_cast<std::size_t>(l)]);
    set(umax, l, Plant::max_command(*g.su[static_cast<std::size_t>(l)]));
  }
  const typename Plant::template Coeffs<W> c = gather<Plant::template Coeffs, W>(pc);

  // The controller: the design's own law for the group (every lane's
  // controller has the same law type: lane_compatible).
  std::array<const Controller*, L> ctrl{};
  for (std::size_t l = 0; l < L; ++l) ctrl[l] = g.su[l]->controller;
  const std::unique_ptr<LawLanes<W>> law = ctrl[0]->lanes(LaneControllers(ctrl.data(), L), sp.control_period, Width<W>{});

  // What the law reads: the true state in lanes (the ideal, noiseless
  // suite), or each lane's own sample (its sensor bank and estimator, their
  // own state and noise streams), unless the filters and the sensors run in
  // lanes too (below): then only the measurement crosses over.
  std::vector<std::unique_ptr<ControlSample>> sample(L);
  const bool measured_lanes = kActuator && !true_state(g, L);
  if (measured_lanes)
    for (std::size_t l = 0; l < L; ++l) sample[l] = std::make_unique<ControlSample>(*g.su[l]);
  // The estimators in lanes when every lane's is of one kind and recursion
  // (Estimator::same_lanes; a run alone runs its own), beside the sensors
  // in lanes when every lane's are the same and plain; an estimator whose
  // lanes need those sensors (direct, levant) runs lane by lane without them.
  std::unique_ptr<EstimatorLanes<W>> est;
  std::optional<SensorLanes<W, L>> sensors;
  static_assert(SensorLanes<W, L>::kChannels == QuarterCarKalman::kChannels, "one channel order");
  if constexpr (L > 1)
    if (measured_lanes) {
      std::array<const Estimator*, L> e{};
      bool same = true;
      for (std::size_t l = 0; l < L && same; ++l) {
        e[l] = sample[l]->estimator();
        same = e[l] && e[0]->same_lanes(*e[l]);
      }
      if (same) est = e[0]->lanes(LaneEstimators(e.data(), L), Width<W>{});
      if (est) {
        std::array<const SensorSuite*, L> suites{};
        std::array<SensorBank*, L> banks{};
        W area{};
        for (std::size_t l = 0; l < L; ++l) {
          suites[l] = &g.su[l]->sensors;
          banks[l] = sample[l]->bank();
          set(area, static_cast<int>(l), Plant::piston_area(*g.su[l]));
        }
        if (SensorLanes<W, L>::applies(suites, banks)) sensors.emplace(first.sensors, sp.control_period, area, banks);
        if (!sensors && e[0]->needs_sensor_lanes()) est.reset();
      }
    }

  typename Plant::template State<W> s;
  {
    W init{};
    for (int l = 0; l < L; ++l) set(init, l, g.su[static_cast<std::size_t>(l)]->sim.initial_stroke);
    s = Plant::at_rest(road(0), init);
  }
  const WkFilter wk(1.0 / h);
  const auto& sections = wk.sections();
  W z1[4] = {}, z2[4] = {};
  typename Plant::template Sums<W> acc;
  W u{}, max_u{}, saturated{};
  long samples = 0;
  std::array<bool, L> live{};
  int live_count = 0;
  for (std::size_t l = 0; l < static_cast<std::size_t>(g.count); ++l) live[l] = true, ++live_count;
  for (int l = g.count; l < L; ++l) law->stop(l);  // the padding lanes

  auto finish = [&](int l, SimStatus status, std::string message, double t_end, long steps) {
    SimResult r;
    r.status = status;
    r.message = std::move(message);
    r.t_end = t_end;
    r.steps = steps;
    const auto ul = static_cast<std::size_t>(l);
    r.metrics = Plant::metrics(lane_of<Plant::template Sums, W>(acc, l), lane(max_u, l),
                               samples ? lane(saturated, l) / static_cast<double>(samples) : 0.0, g.su[ul]->limits,
                               status == SimStatus::ok);
    out[index[ul]] = std::move(r);
    live[ul] = false;
    --live_count;
    // Masked from here on: a benign state, its sums never read again.
    Plant::stop(s, l);
    set(u, l, 0.0);
    law->stop(l);
  };

  // Each live lane's observer (SimulationSetup::on_step) and trace see its
  // own steps, lane by lane.
  bool observe = false, traced = false;
  for (int l = 0; l < g.count; ++l) {
    observe = observe || static_cast<bool>(g.su[static_cast<std::size_t>(l)]->on_step);
    traced = traced || g.trace[static_cast<std::size_t>(l)];
  }
  const long decim = sp.trace_decimation;
  long trace_in = 0;

  // Per step, the work beside the RK4 chain: the metrics (after the settle
  // time), the observer and the trace.
  auto record_here = [&](long n, W xfn) __attribute__((always_inline)) {
    const W ab = Plant::comfort(c, s);
    W wab = ab;
    for (int i = 0; i < 4; ++i) wab = sections[static_cast<std::size_t>(i)].step(wab, z1[i], z2[i]);
    if (observe) {
      const double t = h * static_cast<double>(n);
      const W aw = Plant::observed_wheel_acc(c, s, xfn);
      for (int l = 0; l < L; ++l) {
        const SimulationSetup& su = *g.su[static_cast<std::size_t>(l)];
        if (live[static_cast<std::size_t>(l)] && su.on_step) su.on_step(t, lane(ab, l), lane(aw, l), su.road->label_at(t));
      }
    }
    if (n >= settle_step) Plant::add(acc, c, s, xfn, ab, wab);
    if (traced && trace_in-- == 0) {
      trace_in = decim - 1;
      const double t = h * static_cast<double>(n);
      for (int l = 0; l < L; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        if (!live[ul] || !g.trace[ul]) continue;
        g.trace[ul]->rows.push_back(Plant::trace_row(c, s, xfn, ab, u, l, t, g.su[ul]->road->label_at(t), law->mode(l)));
      }
    }
  };
  auto record_call = [&](long n, W xfn) __attribute__((noinline)) { record_here(n, xfn); };
  // A run alone keeps its state in registers with the record inlined into
  // the step; a group's compiler-chosen call measured faster (docs/tuning.md).
  auto record = [&](long n, W xfn) __attribute__((always_inline)) {
    if constexpr (L == 1) record_here(n, xfn);
    else record_call(n, xfn);
  };

  long control_in = 0;  // steps to the next controller sample (no integer division per step)
  // The road at t is the previous step's road at t + h (the same sample, so
  // the same bits): two road samples a step, not three.
  W xf0 = road(0);
  for (long n = 0; n < nsteps && live_count > 0; ++n) {
    const double t = h * static_cast<double>(n);
    if constexpr (kActuator) {
      if (control_in-- == 0) {
        control_in = every - 1;
        // What the law reads: the ideal suite's measurement (measure_plant)
        // of the lanes' state, the lanes' estimates, or each live lane's own.
        LawInput<W> in = Plant::true_view(c, s, xf0, !measured_lanes);
        if constexpr (L > 1) if (est) {
          // The readings by channel: the lanes' sensors on measure_plant's
          // true values in lanes, or (a Kalman filter's only) each live lane's own bank.
          W reading[QuarterCarKalman::kChannels] = {};
          if (sensors)
          {
            W ba, wa, d, f;
            Plant::sensor_truth(c, s, xf0, ba, wa, d, f);
            sensors->sample(ba, wa, d, f, reading);
          }
          else
            for (int l = 0; l < L; ++l)
              if (live[static_cast<std::size_t>(l)]) {
                const SensorReadings r =
                    sample[static_cast<std::size_t>(l)]->readings(lane_of<Plant::template State, W>(s, l), lane(xf0, l), t);
                set(reading[QuarterCarKalman::body_acc], l, r.body_acc);
                set(reading[QuarterCarKalman::wheel_acc], l, r.wheel_acc);
                set(reading[QuarterCarKalman::stroke], l, r.stroke);
                set(reading[QuarterCarKalman::force], l, r.force);
              }
          est->update(reading, in);
        }
        if (!est && measured_lanes) {
          for (int l = 0; l < L; ++l)
            if (live[static_cast<std::size_t>(l)]) {
              const Measurement m =
                  sample[static_cast<std::size_t>(l)]->measure(lane_of<Plant::template State, W>(s, l), lane(xf0, l), t);
              set_lane<LawInput, W>(in, l, law_input(m));
            }
        }
        W raw;
        law->command(in, t, raw);
        const auto ok = simd::finite(raw);
        if (simd::any(ok == decltype(ok){})) {
          for (int l = 0; l < L; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            if (live[ul] && !simd::is_set(ok, l)) finish(l, SimStatus::diverged, nonfinite_command_message(t, *ctrl[ul]), t, n);
          }
          raw = simd::select(ok, raw, W{});
        }
        // std::clamp(raw, -umax, umax): (v < lo) ? lo : (hi < v) ? hi : v
        u = simd::select(raw < -umax, -umax, simd::select(umax < raw, umax, raw));
        if (est)
          est->applied(u);
        else if (measured_lanes)
          for (int l = 0; l < L; ++l)
            if (live[static_cast<std::size_t>(l)]) sample[static_cast<std::size_t>(l)]->applied(lane(u, l));
        ++samples;
        saturated = simd::select(simd::abs(u) >= umax, saturated + 1.0, saturated);
        max_u = simd::max(max_u, simd::abs(u));
        if (live_count == 0) break;
      }
    }
    record(n, xf0);
    const W xf1 = road(2 * n + 2);
    Plant::template step<kActuator>(c, s, xf0, road(2 * n + 1), xf1, u, h);
    xf0 = xf1;
    const auto bad = Plant::diverged(s);
    if (simd::any(bad)) {
      const double t1 = h * static_cast<double>(n + 1);
      const auto finite = Plant::finite(s);
      for (int l = 0; l < L; ++l)
        if (live[static_cast<std::size_t>(l)] && simd::is_set(bad, l))
          finish(l, SimStatus::diverged, plant_divergence_message(t1, simd::is_set(finite, l), *ctrl[static_cast<std::size_t>(l)], h),
                 t1, n + 1);
    }
  }
  if (live_count == 0) return;
  record(nsteps, xf0);
  for (int l = 0; l < L; ++l)
    if (live[static_cast<std::size_t>(l)]) finish(l, SimStatus::ok, {}, h * static_cast<double>(nsteps), nsteps);
}

}  // namespace

bool lane_compatible(const SimulationSetup& a, const SimulationSetup& b) {
  return a.controller->law_type() == b.controller->law_type() &&
         a.controller->uses_actuator() == b.controller->uses_actuator() && a.sim.dt == b.sim.dt &&
         a.sim.steps() == b.sim.steps() && a.sim.control_period == b.sim.control_period &&
         a.sim.settle_time == b.sim.settle_time;
}

SimResult simulate(const SimulationSetup& su, Trace* trace) {
  check_setup(su);
  if (trace) trace->rows.reserve(static_cast<std::size_t>(su.sim.steps() / su.sim.trace_decimation + 2));
  Group g;
  g.su[0] = &su;
  g.trace[0] = trace;
  g.count = 1;
  std::vector<SimResult> out(1);
  const std::vector<std::size_t> index{0};
  if (su.controller->uses_actuator()) run_group<QuarterCarPlant, true, double>(g, out, index);
  else run_group<QuarterCarPlant, false, double>(g, out, index);
  return out[0];
}

std::vector<SimResult> simulate_lanes(const std::vector<SimulationSetup>& setups) {
  for (const auto& su : setups) check_setup(su);
  std::vector<SimResult> out(setups.size());
  std::vector<bool> done(setups.size(), false);
  for (std::size_t i = 0; i < setups.size(); ++i) {
    if (done[i]) continue;
    // The next kGroupLanes compatible setups from i on, in order.
    Group g;
    std::vector<std::size_t> index;
    for (std::size_t j = i; j < setups.size() && g.count < simd::kGroupLanes; ++j)
      if (!done[j] && lane_compatible(setups[i], setups[j])) {
        g.su[static_cast<std::size_t>(g.count++)] = &setups[j];
        index.push_back(j);
        done[j] = true;
      }
    // A run alone goes as one lane (faster than one live lane of a vector,
    // and no road table); else one vector, a pair or a triple of them (the
    // padding lanes dead).
    auto run = [&]<class W>(W) {
      for (int l = g.count; l < kWidth<W>; ++l) g.su[static_cast<std::size_t>(l)] = g.su[0], index.push_back(index[0]);
      if (setups[i].controller->uses_actuator()) run_group<QuarterCarPlant, true, W>(g, out, index);
      else run_group<QuarterCarPlant, false, W>(g, out, index);
    };
    if (g.count == 1) run(0.0);
    else if (g.count <= kLanes) run(Vec{});
    else if (g.count <= kPairLanes) run(PairVec{});
    else run(simd::GroupVec{});
  }
  return out;
}

}  // namespace raisc
