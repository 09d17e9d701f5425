#pragma once
// The quarter car as the closed loop steps it (closed_loop.cpp's Plant):
// everything the loop knows of a vehicle, over the number type W (a double
// for one run, a lane vector for a group). The half and full car
// (car_plant.hpp) are other structs with these members; the loop does not
// change.
//
//   kCorners, State<W>, Coeffs<W>, Sums<W>  the corners (each a valve, a
//                                 law, sensors), the state, one lane's
//                                 constants, the metric sums (structs of W members only)
//   Roads<W>                      one value per corner (roads, valve commands)
//   coeffs, max_command, piston_area, road, controller   a lane's parts from its setup
//   at_rest, stop                 the initial state, a finished lane's benign one
//   step<kActuator>, diverged, finite  one RK4 step, the divergence rule
//   Observed<W>, observe          what a step's metrics read of the state
//   comfort, rotations            the signals Wk weights [m/s^2] and We weights [rad/s^2]
//   add, metrics                  one step's sums after the settle time, the run's metrics
//   true_views, measurement       what an ideal suite and the sensors read at each corner
//   trace_row, observed           a trace row, the step observer's values
#include <array>

#include "core/model/quarter_car.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/sensor/measurement.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// A corner's road in a setup: the track and how far ahead on it [s].
struct CornerRoad {
  const RoadSignal* road;
  double lead;
};

struct QuarterCarPlant {
  static constexpr int kCorners = 1;
  static constexpr int kRotations = 0;  ///< the body rotations weighted by We (none)
  // The state [m, m/s, N], one lane's constants, the metric sums.
  template <class W> using State = PlantStateT<W>;
  template <class W> using Coeffs = PlantCoeffs<W>;
  template <class W> using Sums = RunAccumulator<W>;
  template <class W> using Roads = std::array<W, 1>;
  /// What a step's metrics read of the state: the body acceleration.
  template <class W> using Observed = W;

  static const PlantCoeffs<double>& coeffs(const SimulationSetup& su) { return su.plant->coeffs(); }
  /// The valve's largest opening [m].
  static double max_command(const SimulationSetup& su) { return su.plant->actuator().max_valve_opening; }
  /// A_p [m^2], for the load-pressure sensor.
  static double piston_area(const SimulationSetup& su) { return su.plant->actuator().piston_area; }
  static CornerRoad road(const SimulationSetup& su, int) { return {su.road, 0.0}; }
  static const Controller* controller(const SimulationSetup& su, int) { return su.controller; }
  /// The corner ahead of corner k on its track (-1: none).
  static constexpr int ahead(int) { return -1; }

  /// At rest in static equilibrium over the road elevation xf [m], plus the
  /// initial stroke on x_b (closed_loop.hpp).
  template <class W>
  RAISC_KERNEL static State<W> at_rest(const Coeffs<W>&, const Roads<W>& xf, W initial_stroke) {
    State<W> s;
    s.xb = xf[0] + initial_stroke;
    s.xw = xf[0];
    return s;
  }
  /// Lane l's state zeroed (a finished lane: benign, never read again).
  template <class W>
  static void stop(State<W>& s, int l) {
    simd::set(s.xb, l, 0.0), simd::set(s.vb, l, 0.0), simd::set(s.xw, l, 0.0), simd::set(s.vw, l, 0.0);
    simd::set(s.fa, l, 0.0);
  }
  /// One RK4 step of h [s] over the road at t, t + h/2, t + h, valve u [m] held.
  template <bool kActuator, class W>
  RAISC_KERNEL static void step(const Coeffs<W>& c, State<W>& s, const Roads<W>& xf0, const Roads<W>& xfm,
                                const Roads<W>& xf1, const Roads<W>& u, double h) {
    plant_rk4_step<kActuator>(c, s, xf0[0], xfm[0], xf1[0], u[0], h);
  }
  template <class W>
  RAISC_KERNEL static auto diverged(const State<W>& s) {
    return plant_diverged(s);
  }
  template <class W>
  RAISC_KERNEL static auto finite(const State<W>& s) {
    return plant_finite(s);
  }
  /// The body acceleration [m/s^2]: the signal of comfort.
  template <class W>
  RAISC_KERNEL static W observe(const Coeffs<W>& c, const State<W>& s, const Roads<W>&) {
    return plant_body_acc(c, s);
  }
  template <class W>
  RAISC_KERNEL static W comfort(W ab) {
    return ab;
  }
  template <class W>
  RAISC_KERNEL static std::array<W, 0> rotations(W) {
    return {};
  }
  /// One step's sums: ab = comfort(), wab its Wk-weighted value.
  template <class W>
  RAISC_KERNEL static void add(Sums<W>& acc, const Coeffs<W>& c, const State<W>& s, const Roads<W>& xf, W ab, W wab,
                               const std::array<W, 0>&) {
    const W d = s.stroke();
    const W tlr = plant_tire_load_ratio(c, s, xf[0]);
    acc.add(ab, wab, d, s.fa, tlr, plant_wheel_acc(c, s, xf[0]));
  }
  /// The run's metrics from its sums (loop_parts.hpp).
  static Metrics metrics(const Sums<double>& a, double max_u, double saturation, const ConstraintLimits& lim, bool ok) {
    return finish_metrics(a, max_u, saturation, lim, ok);
  }
  /// What the ideal, noiseless suite reads (measure_plant in lanes); the
  /// accelerations only when asked for.
  template <class W>
  RAISC_KERNEL static void true_views(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xf, bool accelerations,
                                      std::array<ControllerView<W>, 1>& v) {
    v[0] = {s.xb - s.xw, s.vb - s.vw, s.fa, s.xw - xf[0], s.vb, s.vw, W{}, W{}};
    if (accelerations) v[0].body_acc = plant_body_acc(c, s), v[0].wheel_acc = plant_wheel_acc(c, s, xf[0]);
  }
  /// What the sensors would read of one lane (plant_measurement).
  static Measurement measurement(const Coeffs<double>& c, const State<double>& s, const Roads<double>& xf, int,
                                 double t) {
    return plant_measurement(c, s, xf[0], t);
  }
  /// The step observer's body and wheel accelerations [m/s^2].
  template <class W>
  RAISC_KERNEL static std::array<W, 2> observed(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xf, W ab) {
    return {ab, plant_wheel_acc(c, s, xf[0])};
  }
  /// Lane l's trace row at t [s] (road label given; mode(k): corner k's design mode).
  template <class W, class Mode>
  static TraceRow trace_row(const Coeffs<W>& c, const State<W>& s, const Roads<W>& xfr, W ab, const Roads<W>& ur, int l,
                            double t, char label, const Mode& mode) {
    using simd::lane;
    const W xf = xfr[0], u = ur[0];
    const W aw = plant_wheel_acc(c, s, xf), tlr = plant_tire_load_ratio(c, s, xf), d = s.stroke();
    return {t,           lane(xf, l),  lane(s.xb, l), lane(s.vb, l), lane(s.xw, l),  lane(s.vw, l), lane(s.fa, l),
            lane(d, l),  lane(ab, l),  lane(aw, l),   lane(u, l),    lane(tlr, l),   label,         mode(0)};
  }
};

}  // namespace raisc
