#pragma once
// Inner force loop for designs that compute a desired actuator force F_d
// (skyhook, LQR, ANN): the valve command that makes the actuator force
// follow F_d with first-order dynamics of bandwidth k_f,
//
//   dF_a/dt = lambda_1 U - C_tp alpha F_a - A_p^2 alpha (xb' - xw')   (eq 6-7)
//   U = [C_tp alpha F_a + A_p^2 alpha (xb' - xw') + k_f (F_d - F_a)] / lambda_1
//
// so that dF_a/dt = k_f (F_d - F_a) on the design model (feedback
// linearisation of the valve; Alleyne & Hedrick's force-tracking loop).
// lambda_1 is evaluated for the sign of U, which is the sign of the bracket.
// F_d is first limited to +-force_limit.
#include "core/sensor/measurement.hpp"
#include "core/model/actuator_params.hpp"

namespace raisc {

class ForceLoop {
 public:
  ForceLoop(const ActuatorParams& model, double bandwidth, double force_limit);
  /// Valve opening [m] that drives the measured force m.force to f_desired.
  double command(const Measurement& m, double f_desired) const;
  double bandwidth() const { return kf_; }

 private:
  double kf_, fmax_, valve_k_, ps_, inv_ap_, leak_, hyd_k_;
};

}  // namespace raisc
