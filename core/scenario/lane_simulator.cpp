#include "core/scenario/lane_simulator.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "core/config/config_error.hpp"
#include "core/control/ann.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/control/ihosm.hpp"
#include "core/control/raisc_controller.hpp"
#include "core/control/state_feedback.hpp"
#include "core/estimation/estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/estimation/stroke_clock.hpp"
#include "core/scenario/loop_parts.hpp"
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
/// lane 0 and start dead); up to kLanes run as one Vec, up to 2 kLanes as a
/// PairVec, more as a TripleVec.
struct Group {
  std::array<const SimulationSetup*, simd::kGroupLanes> su{};
  int count = 0;
};

/// Whether a design's own law runs in lanes (HOSM-NSTSM's, I-HOSM's, the ANN's): every
/// lane a controller of class C; their constants (C::coeffs), or nulls.
template <class C, int L>
auto coeff_lanes(const Group& g) {
  using Coeffs = std::remove_cvref_t<decltype(std::declval<const C&>().coeffs())>;
  std::array<const Coeffs*, L> c{};
  for (std::size_t l = 0; l < L; ++l) {
    const auto* p = dynamic_cast<const C*>(g.su[l]->controller);
    if (!p) return std::array<const Coeffs*, L>{};
    c[l] = &p->coeffs();
  }
  return c;
}

/// Whether the state-feedback law (skyhook, LQR) runs in lanes: every lane
/// offers it (Controller::state_feedback).
template <int L>
std::array<const StateFeedbackCoeffs<double>*, L> feedback_lanes(const Group& g) {
  std::array<const StateFeedbackCoeffs<double>*, L> f{};
  for (std::size_t l = 0; l < L; ++l)
    if (!(f[l] = g.su[l]->controller->state_feedback())) return {};
  return f;
}

/// Whether two Kalman filters run the same recursion (the same Steps of
/// every phase, the same delays and predictor, the same fitted channels): a
/// group's filters run in lanes only then.
bool same_recursion(const KalmanLanes& a, const KalmanLanes& b) {
  const QuarterCarKalman &fa = *a.filter, &fb = *b.filter;
  auto same_step = [](const QuarterCarKalman::Step& p, const QuarterCarKalman::Step& q) {
    return p.n == q.n && p.m == q.m && std::memcmp(p.F, q.F, sizeof p.F) == 0 && std::memcmp(p.K, q.K, sizeof p.K) == 0 &&
           std::memcmp(p.g, q.g, sizeof p.g) == 0;
  };
  if (a.fitted != b.fitted || fa.phases() != fb.phases() || fa.delay() != fb.delay()) return false;
  for (int j = 0; j < fa.phases(); ++j)
    if (!same_step(fa.phase_step(static_cast<std::size_t>(j)), fb.phase_step(static_cast<std::size_t>(j)))) return false;
  if (fa.delay() == 0) return true;
  const QuarterCarKalman::Predict &pa = fa.predictor(), &pb = fb.predictor();
  if (pa.n != pb.n || std::memcmp(pa.A, pb.A, sizeof pa.A) != 0 || std::memcmp(pa.b, pb.b, sizeof pa.b) != 0) return false;
  for (int i = 0; i < fa.readings(); ++i)
    if (fa.held_back(i) != fb.held_back(i)) return false;
  return true;
}

/// Every lane's estimator's parts for running it in lanes (part: the
/// Estimator's kalman_lanes, direct_lanes or levant_lanes), each lane's
/// `same` as lane 0's (one recursion, one timing): per lane, or nullopt.
template <int L, class Part, class Same>
auto estimator_lanes(const std::vector<std::unique_ptr<ControlSample>>& sample, Part part, Same same)
    -> std::optional<std::array<typename std::invoke_result_t<Part, const Estimator&>::value_type, L>> {
  std::array<typename std::invoke_result_t<Part, const Estimator&>::value_type, L> p{};
  for (std::size_t l = 0; l < L; ++l) {
    const Estimator* e = sample[l] ? sample[l]->estimator() : nullptr;
    const auto pl = e ? part(*e) : std::nullopt;
    if (!pl || (l > 0 && !same(p[0], *pl))) return std::nullopt;
    p[l] = *pl;
  }
  return p;
}

/// Whether every lane's controller reads the true state (the ideal,
/// noiseless suite): then the measurement is the lanes' state itself.
bool true_state(const Group& g, int lanes) {
  for (int l = 0; l < lanes; ++l)
    if (!g.su[static_cast<std::size_t>(l)]->sensors.ideal() || !g.su[static_cast<std::size_t>(l)]->sensor.noiseless())
      return false;
  return true;
}

/// The group's runs with W = Vec (kLanes), PairVec (2 kLanes lanes) or TripleVec (3 kLanes).
template <bool kActuator, class W>
void run_group(const Group& g, std::vector<SimResult>& out, const std::vector<std::size_t>& index) {
  constexpr int L = kWidth<W>;
  const SimulationSetup& first = *g.su[0];
  const SimulationParams& sp = first.sim;
  const long nsteps = sp.steps();
  const long every = sp.control_every();
  const double h = sp.dt;
  const long settle_step = std::lround(std::ceil(sp.settle_time / h - 1e-9));

  // The road of each lane on the RK4 stage grid: one table per distinct
  // road, in the order of their first lanes, and each lane's index into them.
  std::vector<std::pair<const RoadSignal*, std::vector<double>>> tables;
  std::array<const double*, L> xf_tab{};
  W road_of{};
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
    road_of[static_cast<int>(l)] = static_cast<double>(r);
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
    if (roads == 1) return simd::broadcast(few[0][k], W{});
    if (roads <= kFewRoads) {
      W v = simd::broadcast(few[0][k], W{});
      for (int r = 1; r < roads; ++r)
        v = simd::select(on_road[static_cast<std::size_t>(r)], simd::broadcast(few[static_cast<std::size_t>(r)][k], W{}), v);
      return v;
    }
    W v;
    for (int l = 0; l < L; ++l) v[l] = xf_tab[static_cast<std::size_t>(l)][k];
    return v;
  };

  std::array<const PlantCoeffs<double>*, L> pc{};
  W umax{};
  for (int l = 0; l < L; ++l) {
    pc[static_cast<std::size_t>(l)] = &g.su[static_cast<std::size_t>(l)]->plant->coeffs();
    umax[l] = g.su[static_cast<std::size_t>(l)]->plant->actuator().max_valve_opening;
  }
  const PlantCoeffs<W> c = gather<PlantCoeffs, W>(pc);

  // The controller: HOSM-NSTSM's, skyhook's and LQR's, I-HOSM's or the
  // ANN's law in lanes, or each lane's scalar sample.
  const auto hosm = coeff_lanes<HosmNstsmController, L>(g);
  // Or RAISC's: the same law, each lane's constants those of the set its
  // classifier (scalar, lane by lane: RaiscController::select) has chosen
  // from the accelerations the scalar law's measurement holds (true,
  // noisy, or the sensors' readings).
  std::array<const RaiscController*, L> raisc{};
  bool raisc_law = kActuator && hosm[0] == nullptr;
  for (std::size_t l = 0; l < L && raisc_law; ++l) raisc_law = (raisc[l] = dynamic_cast<const RaiscController*>(g.su[l]->controller));
  const bool vector_law = kActuator && (hosm[0] != nullptr || raisc_law);
  std::optional<HosmCoeffs<W>> hc;  // RAISC's: once the states are reset (below)
  if (vector_law && !raisc_law) hc = gather<HosmCoeffs, W>(hosm);
  W i1{}, i2{};  // the law's integrals (vector_law; RAISC's sets share them)
  // Or skyhook's and LQR's state feedback in lanes.
  const auto feedback = feedback_lanes<L>(g);
  const bool feedback_law = kActuator && !vector_law && feedback[0] != nullptr;
  std::optional<StateFeedbackCoeffs<W>> fc;
  if (feedback_law) fc = gather<StateFeedbackCoeffs, W>(feedback);
  // Or I-HOSM's, with its integrals.
  const auto ihosm = coeff_lanes<IhosmController, L>(g);
  const bool ihosm_law = kActuator && ihosm[0] != nullptr;
  std::optional<IhosmCoeffs<W>> ic;
  if (ihosm_law) ic = gather<IhosmCoeffs, W>(ihosm);
  IhosmStateT<W> is;
  // Or the ANN's.
  const auto ann = coeff_lanes<AnnController, L>(g);
  const bool ann_law = kActuator && ann[0] != nullptr;
  std::optional<AnnCoeffs<W>> ac;
  if (ann_law) ac = gather<AnnCoeffs, W>(ann);
  std::vector<std::unique_ptr<ControlSample>> sample(L);
  std::array<ControllerState, L> cs{};
  // A lanes' law on measured channels reads each lane's own sample (its
  // sensor bank and estimator, their own state and noise streams), unless
  // the filters and the sensors run in lanes too (below): then only the
  // measurement crosses over.
  const bool lane_law = vector_law || feedback_law || ihosm_law || ann_law;
  const bool measured_lanes = kActuator && !(lane_law && true_state(g, L));
  for (std::size_t l = 0; l < L; ++l) {
    g.su[l]->controller->reset(cs[l]);
    if (measured_lanes) sample[l] = std::make_unique<ControlSample>(*g.su[l]);
  }
  if (raisc_law) {  // each lane's set at the start (its reset mode: the default set)
    std::array<const HosmCoeffs<double>*, L> set{};
    for (std::size_t l = 0; l < L; ++l) set[l] = &raisc[l]->coeffs_of(cs[l].mode);
    hc = gather<HosmCoeffs, W>(set);
  }
  // A lanes' law on measured channels through Kalman filters of one
  // recursion (phases, delays and all): the filters in lanes too.
  const auto kl = lane_law && measured_lanes
                      ? estimator_lanes<L>(sample, [](const Estimator& e) { return e.kalman_lanes(); }, same_recursion)
                      : std::nullopt;
  const bool kalman = kl.has_value();
  std::optional<QuarterCarKalman::Recursion<W>> filters;  // the recursion of (*kl)[0].filter, in lanes
  if (kalman) filters.emplace(*(*kl)[0].filter);
  const W* kx = nullptr;  // the filters' estimate at this sample
  W ky[QuarterCarKalman::kChannels] = {};
  W kq{};  // q = lambda_1 U of the held command, on each filter's design model
  std::optional<PlantCoeffs<W>> kmodel;
  if (kalman) {
    std::array<const PlantCoeffs<double>*, L> p{};
    for (std::size_t l = 0; l < L; ++l) p[l] = &(*kl)[l].model;
    kmodel = gather<PlantCoeffs, W>(p);
  }
  // Or `direct` (the readings as they are, the stroke differenced) or
  // `levant` of one stroke timing, in lanes when the sensors are (below).
  const auto dl = lane_law && measured_lanes && !kalman
                      ? estimator_lanes<L>(sample, [](const Estimator& e) { return e.direct_lanes(); },
                                           std::equal_to<StrokeTiming>{})
                      : std::nullopt;
  // (Levant's: one timing, order and period; each lane its own L.)
  auto same_levant = [](const LevantLanes& a, const LevantLanes& b) {
    return a.timing == b.timing && a.coeffs.order == b.coeffs.order && a.coeffs.period == b.coeffs.period;
  };
  const auto ll = lane_law && measured_lanes && !kalman && !dl
                      ? estimator_lanes<L>(sample, [](const Estimator& e) { return e.levant_lanes(); }, same_levant)
                      : std::nullopt;
  // And, beside them, the sensors in lanes when every lane's are the same and plain.
  std::optional<SensorLanes<W, L>> sensors;
  static_assert(SensorLanes<W, L>::kChannels == QuarterCarKalman::kChannels, "one channel order");
  if (kalman || dl || ll) {
    std::array<const SensorSuite*, L> suites{};
    std::array<SensorBank*, L> banks{};
    W area{};
    for (std::size_t l = 0; l < L; ++l) {
      suites[l] = &g.su[l]->sensors;
      banks[l] = sample[l]->bank();
      area[static_cast<int>(l)] = g.su[l]->plant->actuator().piston_area;
    }
    if (SensorLanes<W, L>::applies(suites, banks)) sensors.emplace(first.sensors, sp.control_period, area, banks);
  }
  const bool direct = dl && sensors, levant = ll && sensors;  // else each lane's own sample measures
  StrokeDifference<W> difference(direct ? (*dl)[0] : StrokeTiming{}, sp.control_period);
  // Levant's differentiators: one clock and order, each lane's gains.
  LevantStroke<W> levant_stroke = levant ? LevantStroke<W>((*ll)[0].timing, (*ll)[0].coeffs, sp.control_period)
                                         : LevantStroke<W>();
  W levant_gain[kLevantMaxOrder + 1] = {};
  if (levant)
    for (int i = 0; i <= kLevantMaxOrder; ++i)
      for (int l = 0; l < L; ++l) levant_gain[i][l] = (*ll)[static_cast<std::size_t>(l)].coeffs.gain[static_cast<std::size_t>(i)];

  PlantStateT<W> s;
  {
    const W x0 = road(0);
    W init{};
    for (int l = 0; l < L; ++l) init[l] = g.su[static_cast<std::size_t>(l)]->sim.initial_stroke;
    s.xb = x0 + init;
    s.xw = x0;
  }
  const WkFilter wk(1.0 / h);
  const auto& sections = wk.sections();
  W z1[4] = {}, z2[4] = {};
  RunAccumulator<W> acc;
  W u{}, max_u{}, saturated{};
  long samples = 0;
  std::array<bool, L> live{};
  int live_count = 0;
  for (std::size_t l = 0; l < static_cast<std::size_t>(g.count); ++l) live[l] = true, ++live_count;

  auto finish = [&](int l, SimStatus status, std::string message, double t_end, long steps) {
    SimResult r;
    r.status = status;
    r.message = std::move(message);
    r.t_end = t_end;
    r.steps = steps;
    const auto ul = static_cast<std::size_t>(l);
    r.metrics = finish_metrics(lane_of<RunAccumulator, W>(acc, l), max_u[l], samples ? saturated[l] / samples : 0.0,
                               g.su[ul]->limits, status == SimStatus::ok);
    out[index[ul]] = std::move(r);
    live[ul] = false;
    --live_count;
    // Masked from here on: a benign state, its sums never read again.
    s.xb[l] = s.vb[l] = s.xw[l] = s.vw[l] = s.fa[l] = 0.0;
    u[l] = i1[l] = i2[l] = is.q[l] = is.iz[l] = is.isg[l] = 0.0;
  };

  // Each live lane's observer (SimulationSetup::on_step) sees its own
  // steps, called lane by lane with simulate()'s values.
  bool observe = false;
  for (int l = 0; l < g.count; ++l) observe = observe || static_cast<bool>(g.su[static_cast<std::size_t>(l)]->on_step);

  auto record = [&](long n, W xfn) {
    const W ab = plant_body_acc(c, s);
    W wab = ab;
    for (int i = 0; i < 4; ++i) wab = sections[static_cast<std::size_t>(i)].step(wab, z1[i], z2[i]);
    if (observe) {
      const double t = h * static_cast<double>(n);
      const W aw = plant_wheel_acc(c, s, xfn);
      for (int l = 0; l < L; ++l) {
        const SimulationSetup& su = *g.su[static_cast<std::size_t>(l)];
        if (live[static_cast<std::size_t>(l)] && su.on_step) su.on_step(t, ab[l], aw[l], su.road->label_at(t));
      }
    }
    if (n >= settle_step) {
      const W d = s.stroke();
      const W tlr = plant_tire_load_ratio(c, s, xfn);
      acc.add(ab, wab, d, s.fa, tlr, plant_wheel_acc(c, s, xfn));
    }
  };

  long control_in = 0;  // steps to the next controller sample (no integer division per step)
  for (long n = 0; n < nsteps && live_count > 0; ++n) {
    const double t = h * static_cast<double>(n);
    const W xf0 = road(2 * n);
    if (control_in-- == 0) {
      control_in = every - 1;
      if constexpr (kActuator) {
        W raw;
        if (lane_law) {
          // What the lanes' law reads: the ideal suite's measurement
          // (measure_plant) of the lanes' state, the lanes' Kalman
          // estimates, or each live lane's own.
          W stroke = s.xb - s.xw, rate = s.vb - s.vw, force = s.fa, tire = s.xw - xf0, body_vel = s.vb,
            wheel_vel = s.vw;
          W body_acc{}, wheel_acc{};  // the measurement's accelerations, for RAISC's classifiers
          if (raisc_law && !measured_lanes) body_acc = plant_body_acc(c, s), wheel_acc = plant_wheel_acc(c, s, xf0);
          if (kalman || direct || levant) {
            // The readings by channel: the lanes' sensors on measure_plant's
            // true values in lanes, or (the filter's only) each live lane's own bank.
            W reading[QuarterCarKalman::kChannels] = {};
            if (sensors)
              sensors->sample(plant_body_acc(c, s), plant_wheel_acc(c, s, xf0), s.stroke(), s.fa, reading);
            else
              for (int l = 0; l < L; ++l)
                if (live[static_cast<std::size_t>(l)]) {
                  const SensorReadings r =
                      sample[static_cast<std::size_t>(l)]->readings(lane_of<PlantStateT, W>(s, l), xf0[l], t);
                  reading[QuarterCarKalman::body_acc][l] = r.body_acc;
                  reading[QuarterCarKalman::wheel_acc][l] = r.wheel_acc;
                  reading[QuarterCarKalman::stroke][l] = r.stroke;
                  reading[QuarterCarKalman::force][l] = r.force;
                }
            if (kalman) {
              const KalmanLanes& k0 = (*kl)[0];
              for (int ch = 0, i = 0; ch < QuarterCarKalman::kChannels; ++ch)
                if (k0.fitted[static_cast<std::size_t>(ch)]) ky[i++] = reading[ch];
              kx = filters->update(*(*kl)[0].filter, ky, kq);
              stroke = kx[QuarterCarKalman::kD], body_vel = kx[QuarterCarKalman::kVb], tire = kx[QuarterCarKalman::kE];
              wheel_vel = kx[QuarterCarKalman::kVw], force = kx[QuarterCarKalman::kF];
              rate = kx[QuarterCarKalman::kVb] - kx[QuarterCarKalman::kVw];
            } else {
              // DirectEstimator::update or LevantEstimator::update in lanes:
              // the stroke differenced, or the differentiators fed its fresh
              // readings and carried to the present; the force as read, no
              // velocities, no tyre deflection.
              if (direct) {
                stroke = reading[QuarterCarKalman::stroke];
                rate = difference.update(stroke);
              } else {
                levant_stroke.update(levant_gain, reading[QuarterCarKalman::stroke], stroke, rate);
              }
              force = reading[QuarterCarKalman::force];
              tire = body_vel = wheel_vel = W{};
            }
            // Each passes the accelerometers on as read (KalmanEstimator::update, measured()).
            body_acc = reading[QuarterCarKalman::body_acc], wheel_acc = reading[QuarterCarKalman::wheel_acc];
          } else if (measured_lanes)
            for (int l = 0; l < L; ++l)
              if (live[static_cast<std::size_t>(l)]) {
                const Measurement m =
                    sample[static_cast<std::size_t>(l)]->measure(lane_of<PlantStateT, W>(s, l), xf0[l], t);
                stroke[l] = m.stroke, rate[l] = m.stroke_rate, force[l] = m.force, tire[l] = m.tire_deflection;
                body_vel[l] = m.body_vel, wheel_vel[l] = m.wheel_vel;
                body_acc[l] = m.body_acc, wheel_acc[l] = m.wheel_acc;
              }
          if (raisc_law) {
            // Each live lane's classifier reads the accelerations of its
            // measurement (RaiscController::command's); a new set changes
            // that lane's constants.
            for (int l = 0; l < L; ++l) {
              const auto ul = static_cast<std::size_t>(l);
              if (!live[ul]) continue;
              const int was = cs[ul].mode;
              raisc[ul]->select(wheel_acc[l], body_acc[l], sp.control_period, cs[ul]);
              if (cs[ul].mode != was) set_lane(*hc, l, raisc[ul]->coeffs_of(cs[ul].mode));
            }
          }
          if (vector_law) {
            const HosmTermsT<W> terms = hosm_terms(*hc, stroke, rate, force, tire, i1, i2);
            hosm_integrate(*hc, terms, sp.control_period, i1, i2);
            raw = terms.u;
          } else if (feedback_law) {
            raw = state_feedback_command(*fc, stroke, rate, force, body_vel, tire, wheel_vel);
          } else if (ihosm_law) {
            raw = ihosm_command(*ic, stroke, rate, body_vel, force, sp.control_period, is);
          } else {
            raw = ann_command(*ac, stroke, rate, force, body_vel, wheel_vel);
          }
        } else {
          raw = W{};
          for (int l = 0; l < L; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            if (live[ul]) raw[l] = sample[ul]->command(lane_of<PlantStateT, W>(s, l), xf0[l], t, cs[ul]);
          }
        }
        const auto ok = simd::finite(raw);
        if (simd::any(~ok)) {
          for (int l = 0; l < L; ++l) {
            const auto ul = static_cast<std::size_t>(l);
            if (live[ul] && !ok[l]) finish(l, SimStatus::diverged, nonfinite_command_message(t, *g.su[ul]->controller), t, n);
          }
          raw = simd::select(ok, raw, W{});
        }
        // std::clamp(raw, -umax, umax): (v < lo) ? lo : (hi < v) ? hi : v
        u = simd::select(raw < -umax, -umax, simd::select(umax < raw, umax, raw));
        if (kalman) {
          // q = lambda_1(F_a, U) U at the force estimated now (KalmanEstimator::applied).
          kq = plant_lambda1(*kmodel, kx[QuarterCarKalman::kF], u) * u;
        } else if (measured_lanes && !direct && !levant)  // (theirs do nothing)
          for (int l = 0; l < L; ++l)
            if (live[static_cast<std::size_t>(l)]) sample[static_cast<std::size_t>(l)]->applied(u[l]);
        ++samples;
        saturated = simd::select(simd::abs(u) >= umax, saturated + 1.0, saturated);
        max_u = simd::max(max_u, simd::abs(u));
      }
    }
    record(n, xf0);
    plant_rk4_step<kActuator>(c, s, xf0, road(2 * n + 1), road(2 * n + 2), u, h);
    const auto bad = plant_diverged(s);
    if (simd::any(bad)) {
      const double t1 = h * static_cast<double>(n + 1);
      const auto finite = plant_finite(s);
      for (int l = 0; l < L; ++l)
        if (live[static_cast<std::size_t>(l)] && bad[l])
          finish(l, SimStatus::diverged,
                 plant_divergence_message(t1, finite[l] != 0, *g.su[static_cast<std::size_t>(l)]->controller, h), t1,
                 n + 1);
    }
  }
  if (live_count == 0) return;
  record(nsteps, road(2 * nsteps));
  for (int l = 0; l < L; ++l)
    if (live[static_cast<std::size_t>(l)]) finish(l, SimStatus::ok, {}, h * static_cast<double>(nsteps), nsteps);
}

}  // namespace

bool lane_compatible(const SimulationSetup& a, const SimulationSetup& b) {
  return a.controller->uses_actuator() == b.controller->uses_actuator() &&
         a.sim.dt == b.sim.dt && a.sim.steps() == b.sim.steps() && a.sim.control_period == b.sim.control_period &&
         a.sim.settle_time == b.sim.settle_time;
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
    // A run alone goes scalar (faster than one live lane, and no road table);
    // else one vector, a pair or a triple of them (the padding lanes dead).
    if (g.count == 1) {
      out[i] = simulate(setups[i]);
      continue;
    }
    auto run = [&]<class W>(W) {
      for (int l = g.count; l < kWidth<W>; ++l) g.su[static_cast<std::size_t>(l)] = g.su[0], index.push_back(index[0]);
      if (setups[i].controller->uses_actuator()) run_group<true, W>(g, out, index);
      else run_group<false, W>(g, out, index);
    };
    if (g.count <= kLanes) run(Vec{});
    else if (g.count <= kPairLanes) run(PairVec{});
    else run(simd::GroupVec{});
  }
  return out;
}

}  // namespace raisc
