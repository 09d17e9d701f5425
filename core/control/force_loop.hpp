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
//
// Written once as a template over the value type (T = double for the
// controllers, simd::Vec or simd::PairVec for the closed loop in lanes's
// state-feedback law, state_feedback.hpp), so both paths give the same bits.
#include <string>

#include "core/config/field_registry.hpp"
#include "core/model/actuator_params.hpp"
#include "core/sensor/measurement.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// The loop's constants, per lane when T is a lane vector.
template <class T>
struct ForceLoopCoeffs {
  T kf;              ///< bandwidth k_f [1/s]
  T fmax;            ///< |F_d| limit [N]
  T valve_k, ps;     ///< A_p C_d w alpha / sqrt(rho) of eq (35), P_s [Pa]
  T inv_ap;          ///< 1/A_p [1/m^2]
  T leak, hyd_k;     ///< C_tp alpha [1/s], A_p^2 alpha [N s/m^2 ... N/m per m/s]
};

/// lambda_1 of eq (35) as the controllers' design model has it [N/(s m)]:
/// valve_k sqrt(max(|dp|, 1e-3 P_s)), dp = P_s - sign(n) F_a / A_p, for a
/// command of the sign of n at force fa [N] (|dp| floored so that U = n /
/// lambda_1 stays finite at |F_a| = A_p P_s). The plant keeps dp's sign
/// (plant_lambda1, quarter_car.hpp); the controllers believe the paper.
/// The one home of the floored form: force_loop_command and ihosm_command.
template <class T>
RAISC_KERNEL T model_lambda1(T valve_k, T ps, T inv_ap, T fa, T n) {
  using namespace simd;
  return valve_k * sqrt(max(abs(ps - sign(n) * fa * inv_ap), 1e-3 * ps));
}

/// Valve opening U [m] that drives the measured force [N] to f_desired [N]
/// with the measured stroke rate [m/s] (the bracket above over model_lambda1).
template <class T>
RAISC_KERNEL T force_loop_command(const ForceLoopCoeffs<T>& c, T force, T stroke_rate, T f_desired) {
  using namespace simd;
  // std::clamp(F_d, -fmax, fmax): (v < lo) ? lo : (hi < v) ? hi : v
  const T fd = select(f_desired < -c.fmax, -c.fmax, select(c.fmax < f_desired, c.fmax, f_desired));
  const T n = c.leak * force + c.hyd_k * stroke_rate + c.kf * (fd - force);
  const T lam = model_lambda1(c.valve_k, c.ps, c.inv_ap, force, n);
  return n / lam;
}

/// The force loop's keys, shared by every design that commands a desired
/// force (skyhook, LQR, the ANN, hybrid): controller.force_bandwidth and
/// controller.force_limit.
struct ForceLoopParams {
  double force_bandwidth = 300.0;  ///< k_f of the force loop [1/s]
  double force_limit = 1500.0;     ///< |F_d| limit [N]
  /// limit_doc: what the limit is to the design (the ANN's output scale too).
  void describe(FieldRegistry& r, const std::string& prefix, const std::string& limit_doc = "limit on the desired force");
  std::string validate() const;
};

class ForceLoop {
 public:
  ForceLoop(const ActuatorParams& model, double bandwidth, double force_limit);
  /// Valve opening [m] that drives the measured force m.force to f_desired.
  double command(const Measurement& m, double f_desired) const {
    return force_loop_command(c_, m.force, m.stroke_rate, f_desired);
  }
  double bandwidth() const { return c_.kf; }
  const ForceLoopCoeffs<double>& coeffs() const { return c_; }

 private:
  ForceLoopCoeffs<double> c_;
};

}  // namespace raisc
