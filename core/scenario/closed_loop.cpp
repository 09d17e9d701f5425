#include "core/scenario/closed_loop.hpp"

#include <algorithm>
#include <cmath>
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
#include "core/parallel/interrupt.hpp"
#include "core/scenario/car_plant.hpp"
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

/// Whether every lane's controllers read the true state (the ideal,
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

  // The road under each corner of each lane on the RK4 stage grid (t, t +
  // h/2, t + h for every step; a corner that runs ahead on its track reads
  // it from its lead on). A run alone samples its roads as it goes; in a
  // group, one table per distinct road and lead, in the order of their
  // first lanes, and each lane's index into them, per corner.
  constexpr int K = Plant::kCorners;
  using Roads = typename Plant::template Roads<W>;
  std::array<std::optional<RoadSampler>, K> alone;
  if constexpr (L == 1)
    for (int k = 0; k < K; ++k) {
      const CornerRoad cr = Plant::road(first, k);
      alone[static_cast<std::size_t>(k)].emplace(*cr.road, 0.5 * h, cr.lead);
    }
  struct Table {
    const RoadSignal* road;
    double lead;
    std::vector<double> x;
  };
  std::vector<Table> tables;
  // Per corner: each lane's table, each lane's index (as W), and a few
  // tables' rows broadcast with the mask of their lanes (below).
  constexpr int kFewRoads = 4;
  struct CornerTables {
    std::array<const double*, L> tab{};
    W of{};
    int count = 0;  ///< distinct tables of this corner
    std::array<const double*, kFewRoads> few{};
    std::array<decltype(W{} == 0.0), kFewRoads> on{};
  };
  std::array<CornerTables, K> ct{};
  if constexpr (L > 1)
    for (int k = 0; k < K; ++k) {
      CornerTables& t = ct[static_cast<std::size_t>(k)];
      std::vector<std::size_t> mine;  // this corner's tables, in order of first lane
      for (std::size_t l = 0; l < L; ++l) {
        const CornerRoad cr = Plant::road(*g.su[l], k);
        std::size_t r = 0;
        while (r < tables.size() && !(tables[r].road == cr.road && tables[r].lead == cr.lead)) ++r;
        if (r == tables.size()) {
          const RoadSampler xf(*cr.road, 0.5 * h, cr.lead);
          std::vector<double> x(static_cast<std::size_t>(2 * nsteps + 3));
          for (long j = 0; j < 2 * nsteps + 3; ++j) {
            if ((j & 0xffff) == 0 && interrupt_requested()) break;  // the loop's first step ends the run
            x[static_cast<std::size_t>(j)] = xf(j);
          }
          tables.push_back({cr.road, cr.lead, std::move(x)});  // a moved table keeps its buffer
        }
        std::size_t m = 0;
        while (m < mine.size() && mine[m] != r) ++m;
        if (m == mine.size()) mine.push_back(r);
        t.tab[l] = tables[r].x.data();
        set(t.of, static_cast<int>(l), static_cast<double>(m));
      }
      t.count = static_cast<int>(mine.size());
      for (int r = 0; r < std::min(t.count, kFewRoads); ++r) {
        t.few[static_cast<std::size_t>(r)] = tables[mine[static_cast<std::size_t>(r)]].x.data();
        t.on[static_cast<std::size_t>(r)] = t.of == static_cast<double>(r);
      }
    }
  // Lanes on one road realisation (particles of a swarm) read it once; on a
  // few (a group of a robust tuning's batch straddles two realisations),
  // one broadcast each, chosen per lane by a mask; on more, lane by lane.
  auto corner_road = [&](int k, long j) {
    if constexpr (L == 1) {
      return (*alone[static_cast<std::size_t>(k)])(j);
    } else {
      const CornerTables& t = ct[static_cast<std::size_t>(k)];
      if (t.count == 1) return simd::broadcast(t.few[0][j], W{});
      if (t.count <= kFewRoads) {
        W v = simd::broadcast(t.few[0][j], W{});
        for (int r = 1; r < t.count; ++r)
          v = simd::select(t.on[static_cast<std::size_t>(r)], simd::broadcast(t.few[static_cast<std::size_t>(r)][j], W{}), v);
        return v;
      }
      W v;
      for (int l = 0; l < L; ++l) set(v, l, t.tab[static_cast<std::size_t>(l)][j]);
      return v;
    }
  };
  auto road = [&](long j) {
    Roads r;
    for (int k = 0; k < K; ++k) r[static_cast<std::size_t>(k)] = corner_road(k, j);
    return r;
  };

  using Coeffs = typename Plant::template Coeffs<double>;
  std::array<const Coeffs*, L> pc{};
  W umax{};
  for (int l = 0; l < L; ++l) {
    pc[static_cast<std::size_t>(l)] = &Plant::coeffs(*g.su[static_cast<std::size_t>(l)]);
    set(umax, l, Plant::max_command(*g.su[static_cast<std::size_t>(l)]));
  }
  const typename Plant::template Coeffs<W> c = gather<Plant::template Coeffs, W>(pc);

  // The controllers: per corner, the design's own law for the group (every
  // lane's controller has the same law type: lane_compatible).
  std::array<std::array<const Controller*, L>, K> ctrl{};
  std::array<std::unique_ptr<LawLanes<W>>, K> law;
  for (int k = 0; k < K; ++k) {
    auto& ck = ctrl[static_cast<std::size_t>(k)];
    for (std::size_t l = 0; l < L; ++l) ck[l] = Plant::controller(*g.su[l], k);
    law[static_cast<std::size_t>(k)] = ck[0]->lanes(LaneControllers(ck.data(), L), sp.control_period, Width<W>{});
  }

  // The road ahead (SimulationSetup::preview; check_setup allows it on the
  // quarter car only): a ring of the group's previewed heights, each lane's
  // own sensor filling its lane (np points). At every controller sample after the
  // first, the point that was under the wheel leaves and the sensor's
  // newest enters at the far end (preview_sensor.hpp). Each point is held
  // twice, at i and i + np, so the np points from the head are contiguous.
  // A design held between updates (preview.rate_hz) reads the points from
  // its hold's middle on: the sensor keeps `lag` more.
  const int points = first.preview_points;
  const long preview_every = points > 0 ? first.preview.update_every(sp.control_period) : 1;
  const int np = first.preview.sensor_points(first.speed, sp.control_period);  // what each lane's sensor keeps
  const int lag = np - points;
  std::vector<W> ring(static_cast<std::size_t>(2 * np));
  std::vector<PreviewSensor> ahead;
  int head = 0;
  if (np > 0) {
    ahead.reserve(L);
    std::vector<double> heights(static_cast<std::size_t>(np));
    for (int l = 0; l < L; ++l) {
      const SimulationSetup& su = *g.su[static_cast<std::size_t>(l)];
      ahead.emplace_back(su.preview, *su.road, su.speed, sp.control_period, su.preview_seed);
      if (l >= g.count) continue;  // a padding lane reads nothing
      ahead.back().fill(heights.data());
      for (int i = 0; i < np; ++i) {
        set(ring[static_cast<std::size_t>(i)], l, heights[static_cast<std::size_t>(i)]);
        set(ring[static_cast<std::size_t>(i + np)], l, heights[static_cast<std::size_t>(i)]);
      }
    }
  }

  // A corner behind another on its track hears the modes of the one ahead
  // (LawLanes::lead) as it reaches where they were: after the lead between
  // them over the controller period, per lane.
  std::array<std::optional<ModeRelay>, K> relay;
  for (int k = 0; k < K; ++k)
    if (const int a = Plant::ahead(k); a >= 0) {
      std::vector<long> delay(L);
      for (int l = 0; l < L; ++l) {
        const SimulationSetup& su = *g.su[static_cast<std::size_t>(l)];
        const double gap = (Plant::road(su, a).lead - Plant::road(su, k).lead) / sp.control_period;
        delay[static_cast<std::size_t>(l)] = static_cast<long>(std::min(std::round(gap), static_cast<double>(nsteps)));
      }
      relay[static_cast<std::size_t>(k)].emplace(std::move(delay));
    }

  // What the law reads: the true state in lanes (the ideal, noiseless
  // suite), or each lane's own sample per corner (its sensor bank and
  // estimator, their own state and noise streams), unless the filters and
  // the sensors run in lanes too (below): then only the measurement crosses over.
  std::array<std::vector<std::unique_ptr<ControlSample>>, K> sample;
  const bool measured_lanes = kActuator && !true_state(g, L);
  if (measured_lanes)
    for (int k = 0; k < K; ++k)
      for (std::size_t l = 0; l < L; ++l) sample[static_cast<std::size_t>(k)].push_back(std::make_unique<ControlSample>(*g.su[l], k));
  // The estimators in lanes when every lane's is of one kind and recursion
  // (Estimator::same_lanes; a run alone runs its own), beside the sensors
  // in lanes when every lane's are the same and plain; an estimator whose
  // lanes need those sensors (direct, levant) runs lane by lane without them.
  std::array<std::unique_ptr<EstimatorLanes<W>>, K> est;
  std::array<std::optional<SensorLanes<W, L>>, K> sensors;
  static_assert(SensorLanes<W, L>::kChannels == QuarterCarKalman::kChannels, "one channel order");
  if constexpr (L > 1)
    if (measured_lanes)
      for (std::size_t k = 0; k < K; ++k) {
        std::array<const Estimator*, L> e{};
        bool same = true;
        for (std::size_t l = 0; l < L && same; ++l) {
          e[l] = sample[k][l]->estimator();
          same = e[l] && e[0]->same_lanes(*e[l]);
        }
        if (same) est[k] = e[0]->lanes(LaneEstimators(e.data(), L), Width<W>{});
        if (est[k]) {
          std::array<const SensorSuite*, L> suites{};
          std::array<SensorBank*, L> banks{};
          W area{};
          for (std::size_t l = 0; l < L; ++l) {
            suites[l] = &g.su[l]->sensors;
            banks[l] = sample[k][l]->bank();
            set(area, static_cast<int>(l), Plant::piston_area(*g.su[l]));
          }
          if (SensorLanes<W, L>::applies(suites, banks)) sensors[k].emplace(first.sensors, sp.control_period, area, banks);
          if (!sensors[k] && e[0]->needs_sensor_lanes()) est[k].reset();
        }
      }

  typename Plant::template State<W> s;
  {
    W init{};
    for (int l = 0; l < L; ++l) set(init, l, g.su[static_cast<std::size_t>(l)]->sim.initial_stroke);
    s = Plant::at_rest(c, road(0), init);
  }
  const WkFilter wk(1.0 / h);
  const auto& sections = wk.sections();
  W z1[4] = {}, z2[4] = {};
  // The body's rotations (a half or full car's) through We.
  constexpr int R = Plant::kRotations;
  const WeFilter we(1.0 / h);
  const auto& we_sections = we.sections();
  std::array<std::array<W, 3>, R> we_z1{}, we_z2{};
  typename Plant::template Sums<W> acc;
  Roads u{};
  W max_u{}, saturated{};
  long samples = 0;
  std::array<bool, L> live{};
  int live_count = 0;
  for (std::size_t l = 0; l < static_cast<std::size_t>(g.count); ++l) live[l] = true, ++live_count;
  for (int l = g.count; l < L; ++l)  // the padding lanes
    for (auto& lk : law) lk->stop(l);

  auto finish = [&](int l, SimStatus status, std::string message, double t_end, long steps) {
    SimResult r;
    r.status = status;
    r.message = std::move(message);
    r.t_end = t_end;
    r.steps = steps;
    const auto ul = static_cast<std::size_t>(l);
    r.metrics = Plant::metrics(lane_of<Plant::template Sums, W>(acc, l), lane(max_u, l),
                               samples ? lane(saturated, l) / static_cast<double>(samples * K) : 0.0, g.su[ul]->limits,
                               status == SimStatus::ok);
    out[index[ul]] = std::move(r);
    live[ul] = false;
    --live_count;
    // Masked from here on: a benign state, its sums never read again.
    Plant::stop(s, l);
    for (int k = 0; k < K; ++k) set(u[static_cast<std::size_t>(k)], l, 0.0), law[static_cast<std::size_t>(k)]->stop(l);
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
  auto record_here = [&](long n, const Roads& xfn) __attribute__((always_inline)) {
    const auto o = Plant::observe(c, s, xfn);
    const W ab = Plant::comfort(o);
    W wab = ab;
    for (int i = 0; i < 4; ++i) wab = sections[static_cast<std::size_t>(i)].step(wab, z1[i], z2[i]);
    std::array<W, R> wrot = Plant::rotations(o);
    for (std::size_t r = 0; r < static_cast<std::size_t>(R); ++r)
      for (std::size_t i = 0; i < 3; ++i) wrot[r] = we_sections[i].step(wrot[r], we_z1[r][i], we_z2[r][i]);
    if (observe) {
      const double t = h * static_cast<double>(n);
      const auto [ob, ow] = Plant::observed(c, s, xfn, o);
      for (int l = 0; l < L; ++l) {
        const SimulationSetup& su = *g.su[static_cast<std::size_t>(l)];
        if (live[static_cast<std::size_t>(l)] && su.on_step)
          su.on_step(t, lane(ob, l), lane(ow, l), Plant::road(su, 0).road->label_at(t + Plant::road(su, 0).lead));
      }
    }
    if (n >= settle_step) Plant::add(acc, c, s, xfn, o, wab, wrot);
    if (traced && trace_in-- == 0) {
      trace_in = decim - 1;
      const double t = h * static_cast<double>(n);
      for (int l = 0; l < L; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        if (!live[ul] || !g.trace[ul]) continue;
        const CornerRoad r0 = Plant::road(*g.su[ul], 0);
        g.trace[ul]->add(Plant::trace_row(c, s, xfn, o, u, l, t, r0.road->label_at(t + r0.lead),
                                          [&](int k) { return law[static_cast<std::size_t>(k)]->mode(l); }));
      }
    }
  };
  auto record_call = [&](long n, const Roads& xfn) __attribute__((noinline)) { record_here(n, xfn); };
  // A run alone keeps its state in registers with the record inlined into
  // the step; a group's compiler-chosen call measured faster (docs/tuning.md).
  auto record = [&](long n, const Roads& xfn) __attribute__((always_inline)) {
    if constexpr (L == 1) record_here(n, xfn);
    else record_call(n, xfn);
  };

  long control_in = 0;  // steps to the next controller sample (no integer division per step)
  // The road at t is the previous step's road at t + h (the same sample, so
  // the same bits): two road samples a step, not three.
  Roads xf0 = road(0);
  // What lane l's sensors at corner k would read (a lane whose sensors and
  // estimator run lane by lane).
  auto lane_measurement = [&](int l, int k, double t) {
    std::array<double, K> xr{};
    for (int j = 0; j < K; ++j) xr[static_cast<std::size_t>(j)] = lane(xf0[static_cast<std::size_t>(j)], l);
    return Plant::measurement(*pc[static_cast<std::size_t>(l)], lane_of<Plant::template State, W>(s, l), xr, k, t);
  };
  for (long n = 0; n < nsteps && live_count > 0; ++n) {
    const double t = h * static_cast<double>(n);
    // A front end's stop (core/parallel/interrupt.hpp), looked at every
    // 2^14 steps: the run ends as an error that its caller never reports.
    if ((n & 0x3fff) == 0 && interrupt_requested()) {
      for (int l = 0; l < g.count; ++l)
        if (live[static_cast<std::size_t>(l)]) finish(l, SimStatus::error, "interrupted", t, n);
      break;
    }
    if constexpr (kActuator) {
      if (control_in-- == 0) {
        control_in = every - 1;
        // What each corner's law reads: the ideal suite's measurement
        // (measure_plant) of the lanes' state, the lanes' estimates, or each
        // live lane's own; every corner's first (a design of the whole car
        // reads them all: LawLanes::car), then the commands.
        std::array<LawInput<W>, K> view;
        Plant::true_views(c, s, xf0, !measured_lanes, view);
        // The sensors in lanes read the true values, the accelerations
        // included: every corner's at once, the first time one needs them.
        [[maybe_unused]] std::array<LawInput<W>, K> truth;
        [[maybe_unused]] bool have_truth = false;
        for (int k = 0; k < K; ++k) {
          const auto uk = static_cast<std::size_t>(k);
          LawInput<W>& in = view[uk];
          if constexpr (L > 1) if (est[uk]) {
            // The readings by channel: the lanes' sensors on measure_plant's
            // true values in lanes, or (a Kalman filter's only) each live lane's own bank.
            W reading[QuarterCarKalman::kChannels] = {};
            if (sensors[uk])
            {
              if (!have_truth) Plant::true_views(c, s, xf0, true, truth), have_truth = true;
              const LawInput<W>& tr = truth[uk];
              sensors[uk]->sample(tr.body_acc, tr.wheel_acc, tr.stroke, tr.force, reading);
            }
            else
              for (int l = 0; l < L; ++l)
                if (live[static_cast<std::size_t>(l)]) {
                  const SensorReadings r = sample[uk][static_cast<std::size_t>(l)]->readings(lane_measurement(l, k, t));
                  set(reading[QuarterCarKalman::body_acc], l, r.body_acc);
                  set(reading[QuarterCarKalman::wheel_acc], l, r.wheel_acc);
                  set(reading[QuarterCarKalman::stroke], l, r.stroke);
                  set(reading[QuarterCarKalman::force], l, r.force);
                }
            est[uk]->update(reading, in);
          }
          if (!est[uk] && measured_lanes) {
            for (int l = 0; l < L; ++l)
              if (live[static_cast<std::size_t>(l)]) {
                const Measurement m = sample[uk][static_cast<std::size_t>(l)]->measure(lane_measurement(l, k, t));
                set_lane<LawInput, W>(in, l, law_input(m));
              }
          }
        }
        if (np > 0) {
          if (samples > 0) {
            for (int l = 0; l < g.count; ++l)
              if (live[static_cast<std::size_t>(l)]) {
                const double x = ahead[static_cast<std::size_t>(l)].next(samples);
                set(ring[static_cast<std::size_t>(head)], l, x);
                set(ring[static_cast<std::size_t>(head + np)], l, x);
              }
            head = head + 1 == np ? 0 : head + 1;
          }
          if (samples % preview_every == 0) law[0]->preview(ring.data() + head + lag, points);
        }
        for (int k = 0; k < K; ++k) {
          const auto uk = static_cast<std::size_t>(k);
          const LawInput<W>& in = view[uk];
          if constexpr (K > 1) law[uk]->car(view, k);
          if (relay[uk])
            for (int l = 0; l < L; ++l) {
              const int m = relay[uk]->pass(l, samples, law[static_cast<std::size_t>(Plant::ahead(k))]->mode(l));
              if (m >= 0) law[uk]->lead(l, m);
            }
          W raw;
          law[uk]->command(in, t, raw);
          const auto ok = simd::finite(raw);
          if (simd::any(ok == decltype(ok){})) {
            for (int l = 0; l < L; ++l) {
              const auto ul = static_cast<std::size_t>(l);
              if (live[ul] && !simd::is_set(ok, l)) finish(l, SimStatus::diverged, nonfinite_command_message(t, *ctrl[uk][ul]), t, n);
            }
            raw = simd::select(ok, raw, W{});
          }
          // std::clamp(raw, -umax, umax): (v < lo) ? lo : (hi < v) ? hi : v
          W& uc = u[uk];
          uc = simd::select(raw < -umax, -umax, simd::select(umax < raw, umax, raw));
          if (est[uk])
            est[uk]->applied(uc);
          else if (measured_lanes)
            for (int l = 0; l < L; ++l)
              if (live[static_cast<std::size_t>(l)]) sample[uk][static_cast<std::size_t>(l)]->applied(lane(uc, l));
          saturated = simd::select(simd::abs(uc) >= umax, saturated + 1.0, saturated);
          max_u = simd::max(max_u, simd::abs(uc));
        }
        ++samples;
        if (live_count == 0) break;
      }
    }
    record(n, xf0);
    const Roads xf1 = road(2 * n + 2);
    Plant::template step<kActuator>(c, s, xf0, road(2 * n + 1), xf1, u, h);
    xf0 = xf1;
    const auto bad = Plant::diverged(s);
    if (simd::any(bad)) {
      const double t1 = h * static_cast<double>(n + 1);
      const auto finite = Plant::finite(s);
      for (int l = 0; l < L; ++l)
        if (live[static_cast<std::size_t>(l)] && simd::is_set(bad, l))
          finish(l, SimStatus::diverged, plant_divergence_message(t1, simd::is_set(finite, l), *ctrl[0][static_cast<std::size_t>(l)], h),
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
  return a.layout() == b.layout() && a.design()->law_type() == b.design()->law_type() &&
         a.design()->uses_actuator() == b.design()->uses_actuator() && a.sim.dt == b.sim.dt &&
         a.sim.steps() == b.sim.steps() && a.sim.control_period == b.sim.control_period &&
         a.sim.settle_time == b.sim.settle_time && a.preview_points == b.preview_points &&
         (a.preview_points == 0 || a.preview.update_every(a.sim.control_period) == b.preview.update_every(b.sim.control_period));
}

namespace {
/// Runs a group of setups of one layout with the plant of that layout.
template <class W>
void run_layout(const Group& g, std::vector<SimResult>& out, const std::vector<std::size_t>& index) {
  const SimulationSetup& su = *g.su[0];
  const bool act = su.design()->uses_actuator();
  switch (su.layout()) {
    case VehicleLayout::quarter:
      return act ? run_group<QuarterCarPlant, true, W>(g, out, index) : run_group<QuarterCarPlant, false, W>(g, out, index);
    case VehicleLayout::half:
      return act ? run_group<CarPlant<2>, true, W>(g, out, index) : run_group<CarPlant<2>, false, W>(g, out, index);
    case VehicleLayout::full:
      return act ? run_group<CarPlant<4>, true, W>(g, out, index) : run_group<CarPlant<4>, false, W>(g, out, index);
  }
}
}  // namespace

SimResult simulate(const SimulationSetup& su, Trace* trace) {
  check_setup(su);
  if (trace) {
    trace->layout = su.layout();
    const auto rows = static_cast<std::size_t>(su.sim.steps() / su.sim.trace_decimation + 2);
    if (trace->layout == VehicleLayout::quarter) trace->rows.reserve(rows);
    else trace->car_rows.reserve(rows);
  }
  Group g;
  g.su[0] = &su;
  g.trace[0] = trace;
  g.count = 1;
  std::vector<SimResult> out(1);
  const std::vector<std::size_t> index{0};
  run_layout<double>(g, out, index);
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
      run_layout<W>(g, out, index);
    };
    if (g.count == 1) run(0.0);
    else if (g.count <= kLanes) run(Vec{});
    else if (g.count <= kPairLanes) run(PairVec{});
    else run(simd::GroupVec{});
  }
  return out;
}

}  // namespace raisc
