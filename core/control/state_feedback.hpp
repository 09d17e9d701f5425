#pragma once
// Linear state feedback through the inner force loop, the law of skyhook
// and LQR, written once over the value type (T = double for the
// controllers, a lane vector for the closed loop in lanes, which runs it in
// lanes as StateFeedbackLaw):
//
//   F_d = -(k_0 x_1 + k_1 xb' + k_2 (x_w - x_f) + k_3 xw')   [N]
//   U   = force loop (force_loop.hpp) of F_d                 [m]
//
// with x_1 = x_b - x_w the stroke [m], xb', xw' the body and wheel
// velocities [m/s] and x_w - x_f the tyre deflection [m]; gains in N/m and
// N s/m. Skyhook is k = (0, c_sky, 0, c_ground) (skyhook.hpp), LQR the CARE
// gain K of its weights (lqr.hpp).
#include "core/control/force_loop.hpp"
#include "core/control/law_controller.hpp"

namespace raisc {

/// The law's gains and its force loop, per lane when T is a lane vector.
template <class T>
struct StateFeedbackCoeffs {
  T k0, k1, k2, k3;  ///< on stroke [N/m], xb' [N s/m], x_w - x_f [N/m], xw' [N s/m]
  ForceLoopCoeffs<T> loop;
};

/// F_d of the law [N].
template <class T>
RAISC_KERNEL T state_feedback_force(const StateFeedbackCoeffs<T>& c, T stroke, T body_vel, T tire_deflection,
                                    T wheel_vel) {
  return -(c.k0 * stroke + c.k1 * body_vel + c.k2 * tire_deflection + c.k3 * wheel_vel);
}

/// Valve opening U [m]: the force loop driving the measured force [N] to F_d.
template <class T>
RAISC_KERNEL T state_feedback_command(const StateFeedbackCoeffs<T>& c, T stroke, T stroke_rate, T force,
                                      T body_vel, T tire_deflection, T wheel_vel) {
  return force_loop_command(c.loop, force, stroke_rate,
                            state_feedback_force(c, stroke, body_vel, tire_deflection, wheel_vel));
}

/// The law as the loop runs it (law_controller.hpp): no state. Skyhook and
/// LQR are both this law with their own gains, so their lanes share groups.
struct StateFeedbackLaw {
  template <class T>
  using Coeffs = StateFeedbackCoeffs<T>;
  template <class T>
  struct State {};
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>& in, double, State<T>&) {
    return state_feedback_command(c, in.stroke, in.stroke_rate, in.force, in.body_vel, in.tire_deflection,
                                  in.wheel_vel);
  }
};

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::StateFeedbackLaw);
