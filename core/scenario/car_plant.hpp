#pragma once
// The half car (N = 2) and the full car (N = 4) as the closed loop steps
// them: the members of quarter_car_plant.hpp's concept over car_model.hpp's
// equations (V1-V4). Each corner has its own valve, law, sensors and
// estimator; the comfort signal is the heave acceleration at the CG
// (docs/vehicle.md "Metrics").
#include <algorithm>
#include <array>
#include <cmath>

#include "core/model/car_model.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/scenario/quarter_car_plant.hpp"
#include "core/sensor/measurement.hpp"
#include "core/signal/wk_weighting.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// The sums of an N-corner run after the settle time (a struct of T members only).
template <class T, int N>
struct CarSums {
  T n{}, heave2{}, wk2{}, pitch2{}, roll2{}, pitch_we2{}, roll_we2{};
  T bacc2[N]{}, stroke2[N]{}, force2[N]{}, tlr2[N]{}, wacc2[N]{};
  T max_stroke[N]{}, max_force[N]{}, max_tlr[N]{};
};

template <int N>
struct CarPlant {
  static constexpr int kCorners = N;
  static constexpr int kRotations = N == 4 ? 2 : 1;  ///< pitch (and roll), weighted by We
  template <class W> using State = CarStateT<W, N>;
  template <class W> using Coeffs = CarCoeffs<W, N>;
  template <class W> using Sums = CarSums<W, N>;
  template <class W> using Roads = std::array<W, N>;
  template <class W> using Observed = CarAccT<W, N>;

  static const CarModel<N>& model(const SimulationSetup& su) {
    if constexpr (N == 2) return *su.half_car;
    else return *su.full_car;
  }
  static const Coeffs<double>& coeffs(const SimulationSetup& su) { return model(su).coeffs(); }
  static double max_command(const SimulationSetup& su) { return model(su).actuator().max_valve_opening; }
  static double piston_area(const SimulationSetup& su) { return model(su).actuator().piston_area; }
  static CornerRoad road(const SimulationSetup& su, int i) {
    const CornerSetup& c = su.corners[static_cast<std::size_t>(i)];
    return {c.road, c.lead};
  }
  static const Controller* controller(const SimulationSetup& su, int i) {
    return su.corners[static_cast<std::size_t>(i)].controller;
  }
  /// A rear corner's corner ahead: the front corner on its track.
  static constexpr int ahead(int i) { return i >= N / 2 ? i - N / 2 : -1; }

  /// At rest over the roads under the wheels: each wheel on its road, the
  /// body the plane through them (least squares for the full car's four
  /// points: exact when they lie in a plane, else a small warp the settle
  /// time lets decay), plus the initial stroke in heave.
  template <class W>
  RAISC_KERNEL static State<W> at_rest(const Coeffs<W>& c, const Roads<W>& xr, W initial_stroke) {
    State<W> s;
    for (int i = 0; i < N; ++i) s.xw[i] = xr[static_cast<std::size_t>(i)];
    constexpr int rear = N / 2;  // the first rear corner
    if constexpr (N == 2) {
      s.th = (xr[0] - xr[1]) / (c.x[0] - c.x[1]);
      s.z = xr[1] - c.x[1] * s.th;
    } else {
      const W front = 0.5 * (xr[0] + xr[1]), back = 0.5 * (xr[2] + xr[3]);
      s.th = (front - back) / (c.x[0] - c.x[rear]);
      s.z = back - c.x[rear] * s.th;
      s.ph = 0.5 * ((xr[0] - xr[1]) + (xr[2] - xr[3])) / (c.y[0] - c.y[1]);
    }
    s.z = s.z + initial_stroke;
    return s;
  }
  template <class W>
  static void stop(State<W>& s, int l) {
    for (W* v : {&s.z, &s.vz, &s.th, &s.vth, &s.ph, &s.vph}) simd::set(*v, l, 0.0);
    for (int i = 0; i < N; ++i) simd::set(s.xw[i], l, 0.0), simd::set(s.vw[i], l, 0.0), simd::set(s.fa[i], l, 0.0);
  }
  template <bool kActuator, class W>
  RAISC_KERNEL static void step(const Coeffs<W>& c, State<W>& s, const Roads<W>& xr0, const Roads<W>& xrm,
                                const Roads<W>& xr1, const Roads<W>& u, double h) {
    car_rk4_step<kActuator>(c, s, xr0, xrm, xr1, u, h);
  }
  template <class W>
  RAISC_KERNEL static auto finite(const State<W>& s) {
    W sum = s.z + s.vz + s.th + s.vth + s.ph + s.vph;
    for (int i = 0; i < N; ++i) sum = sum + s.xw[i] + s.vw[i] + s.fa[i];
    return simd::finite(sum);
  }
  /// As plant_diverged: non-finite, or |z|, |theta|, |phi|, |x_w| > 1e3 or |F_a| > 1e9 N.
  template <class W>
  RAISC_KERNEL static auto diverged(const State<W>& s) {
    const auto ok = finite(s);
    auto bad = (ok == decltype(ok){});
#ifdef __clang__
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wbitwise-instead-of-logical"
#endif
    bad = bad | (simd::abs(s.z) > 1e3) | (simd::abs(s.th) > 1e3) | (simd::abs(s.ph) > 1e3);
    for (int i = 0; i < N; ++i) bad = bad | (simd::abs(s.xw[i]) > 1e3) | (simd::abs(s.fa[i]) > 1e9);
#ifdef __clang__
#pragma clang diagnostic pop
#endif
    return bad;
  }
  /// The accelerations of the state (V3, V4).
  template <class W>
  RAISC_KERNEL static Observed<W> observe(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xr) {
    return car_acc<true>(c, s, xr);
  }
  /// The heave acceleration at the CG [m/s^2]: the signal Wk weights.
  template <class W>
  RAISC_KERNEL static W comfort(const Observed<W>& a) {
    return a.z;
  }
  /// Pitch (and roll) acceleration [rad/s^2]: the signals We weights.
  template <class W>
  RAISC_KERNEL static std::array<W, kRotations> rotations(const Observed<W>& a) {
    if constexpr (N == 4) return {a.th, a.ph};
    else return {a.th};
  }
  template <class W>
  RAISC_KERNEL static W body_acc_over(const Coeffs<W>& c, const CarAccT<W, N>& a, int i) {
    W b = a.z + c.x[i] * a.th;
    if constexpr (N == 4) b = b + c.y[i] * a.ph;
    return b;
  }
  /// One step's sums: a = observe(), wab the Wk-weighted heave, we the
  /// We-weighted rotations.
  template <class W>
  RAISC_KERNEL static void add(Sums<W>& acc, const Coeffs<W>& c, const State<W>& s, const Roads<W>& xr,
                               const Observed<W>& a, W wab, const std::array<W, kRotations>& we) {
    acc.n = acc.n + 1.0;
    acc.heave2 = acc.heave2 + a.z * a.z;
    acc.wk2 = acc.wk2 + wab * wab;
    acc.pitch2 = acc.pitch2 + a.th * a.th;
    acc.pitch_we2 = acc.pitch_we2 + we[0] * we[0];
    if constexpr (N == 4) {
      acc.roll2 = acc.roll2 + a.ph * a.ph;
      acc.roll_we2 = acc.roll_we2 + we[1] * we[1];
    }
    for (int i = 0; i < N; ++i) {
      const W bi = body_acc_over(c, a, i), d = car_stroke(c, s, i);
      const W tlr = car_tire_load_ratio(c, s, xr, i);
      acc.bacc2[i] = acc.bacc2[i] + bi * bi;
      acc.stroke2[i] = acc.stroke2[i] + d * d;
      acc.force2[i] = acc.force2[i] + s.fa[i] * s.fa[i];
      acc.tlr2[i] = acc.tlr2[i] + tlr * tlr;
      acc.wacc2[i] = acc.wacc2[i] + a.w[i] * a.w[i];
      acc.max_stroke[i] = simd::max(acc.max_stroke[i], simd::abs(d));
      acc.max_force[i] = simd::max(acc.max_force[i], simd::abs(s.fa[i]));
      acc.max_tlr[i] = simd::max(acc.max_tlr[i], tlr);
    }
  }
  /// The run's metrics: each corner's, the heave at the CG in the quarter
  /// car's body fields, the worst corner in its other fields.
  static Metrics metrics(const Sums<double>& a, double max_u, double saturation, const ConstraintLimits& lim, bool ok) {
    Metrics m;
    const double k = a.n > 0 ? 1.0 / a.n : 0.0;
    m.rms_body_acc = m.rms_heave_acc = std::sqrt(a.heave2 * k);
    m.rms_body_acc_wk = std::sqrt(a.wk2 * k);
    m.rms_pitch_acc = std::sqrt(a.pitch2 * k);
    m.rms_roll_acc = std::sqrt(a.roll2 * k);
    m.rms_pitch_acc_we = std::sqrt(a.pitch_we2 * k);
    m.rms_roll_acc_we = std::sqrt(a.roll_we2 * k);
    m.vibration_total_value = vibration_total_value(m.rms_body_acc_wk, m.rms_pitch_acc_we, m.rms_roll_acc_we);
    m.max_abs_command = max_u;
    m.command_saturation = saturation;
    m.constraints_ok = ok;
    for (int i = 0; i < N; ++i) {
      CornerMetrics& c = m.corner[static_cast<std::size_t>(i)];
      c.rms_body_acc = std::sqrt(a.bacc2[i] * k);
      c.rms_stroke = std::sqrt(a.stroke2[i] * k);
      c.rms_force = std::sqrt(a.force2[i] * k);
      c.rms_tire_load_ratio = std::sqrt(a.tlr2[i] * k);
      c.rms_wheel_acc = std::sqrt(a.wacc2[i] * k);
      c.max_abs_stroke = a.max_stroke[i], c.max_abs_force = a.max_force[i], c.max_tire_load_ratio = a.max_tlr[i];
      m.max_abs_stroke = std::max(m.max_abs_stroke, c.max_abs_stroke);
      m.rms_stroke = std::max(m.rms_stroke, c.rms_stroke);
      m.max_abs_force = std::max(m.max_abs_force, c.max_abs_force);
      m.rms_force = std::max(m.rms_force, c.rms_force);
      m.max_tire_load_ratio = std::max(m.max_tire_load_ratio, c.max_tire_load_ratio);
      m.rms_tire_load_ratio = std::max(m.rms_tire_load_ratio, c.rms_tire_load_ratio);
      m.rms_wheel_acc = std::max(m.rms_wheel_acc, c.rms_wheel_acc);
    }
    m.constraints_ok = ok && m.max_abs_stroke <= lim.max_stroke && m.max_abs_force <= lim.max_force &&
                       m.max_tire_load_ratio < lim.max_tire_load_ratio;
    return m;
  }
  /// Every corner as its sensors see it (a quarter car's view of each
  /// corner); the accelerations (one car_acc for all corners) only when asked for.
  template <class W>
  RAISC_KERNEL static void true_views(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xr, bool accelerations,
                                      std::array<ControllerView<W>, N>& v) {
    for (int i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const W vb = car_body_vel(c, s, i);
      v[ui] = {car_stroke(c, s, i), vb - s.vw[i], s.fa[i], s.xw[i] - xr[ui], vb, s.vw[i], W{}, W{}};
    }
    if (accelerations) {
      const CarAccT<W, N> a = car_acc<true>(c, s, xr);
      for (int i = 0; i < N; ++i) v[static_cast<std::size_t>(i)].body_acc = body_acc_over(c, a, i), v[static_cast<std::size_t>(i)].wheel_acc = a.w[i];
    }
  }
  static Measurement measurement(const Coeffs<double>& c, const State<double>& s, const Roads<double>& xr, int i,
                                 double t) {
    std::array<ControllerView<double>, N> views;
    true_views(c, s, xr, true, views);
    const ControllerView<double>& v = views[static_cast<std::size_t>(i)];
    Measurement m;
    m.t = t;
    m.stroke = v.stroke, m.stroke_rate = v.stroke_rate, m.force = v.force, m.tire_deflection = v.tire_deflection;
    m.body_vel = v.body_vel, m.wheel_vel = v.wheel_vel, m.body_acc = v.body_acc, m.wheel_acc = v.wheel_acc;
    return m;
  }
  /// The step observer's body and wheel accelerations: corner 0's (the
  /// front, or front left, wheel and the body over it).
  template <class W>
  RAISC_KERNEL static std::array<W, 2> observed(const Coeffs<W>& c, const State<W>&, const Roads<W>&, const Observed<W>& a) {
    return {body_acc_over(c, a, 0), a.w[0]};
  }
  /// Lane l's trace row at t [s]: car_trace_columns' values in order.
  template <class W, class Mode>
  static CarTraceRow trace_row(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xr, const Observed<W>& a,
                               const Roads<W>& u, int l, double t, char label, const Mode& mode) {
    using simd::lane;
    CarTraceRow r;
    r.t = t;
    r.road_class = label;
    auto& v = r.values;
    v = {lane(s.z, l), lane(s.vz, l), lane(s.th, l), lane(s.vth, l)};
    if constexpr (N == 4) v.insert(v.end(), {lane(s.ph, l), lane(s.vph, l)});
    v.insert(v.end(), {lane(a.z, l), lane(a.th, l)});
    if constexpr (N == 4) v.push_back(lane(a.ph, l));
    for (int i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const W tlr = car_tire_load_ratio(c, s, xr, i);
      v.insert(v.end(), {lane(xr[ui], l), lane(s.xw[i], l), lane(s.vw[i], l), lane(s.fa[i], l),
                         lane(car_stroke(c, s, i), l), lane(body_acc_over(c, a, i), l), lane(a.w[i], l), lane(u[ui], l),
                         lane(tlr, l), static_cast<double>(mode(i))});
    }
    return r;
  }
};

}  // namespace raisc
