#pragma once
// LQR / H2-optimal full-state feedback on the linearised quarter car with an
// ideal force actuator: the reference for what linear optimal control can
// do with the same force budget.
//
// State z = [x_b - x_w, xb', x_w - x_f, xw'], input F, road velocity xf' as
// the disturbance (white for ISO 8608 with W = 2, so the LQR gain is also
// the H2-optimal state feedback for this cost):
//
//   J = E[ xb''^2 + w_stroke (x1/0.08)^2 + w_tire (k_t (x_w - x_f)/F_st)^2
//          + w_force (F/1500)^2 ]
//
// with xb'' = (-k_s x1 - c_p (xb' - xw') + F)/m_b, so J has a cross term.
// The CARE is solved through the stable invariant subspace of the
// Hamiltonian. F_d = -K z is realised by the inner force loop.
#include <array>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/controller.hpp"
#include "core/control/force_loop.hpp"
#include "core/control/gain_range.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

struct LqrParams {
  double w_stroke = 0.0;  ///< weight on (stroke / 0.08 m)^2, tuned [0, 1000]
  double w_tire = 5.0;    ///< weight on S_c^2, tuned [0, 1000]
  double w_force = 0.1;   ///< weight on (F / 1500 N)^2, tuned [1e-3, 1000]
  double force_bandwidth = 300.0;  ///< k_f of the force loop [1/s]
  double force_limit = 1500.0;     ///< |F_d| limit [N]

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {w_stroke, w_tire, w_force}; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// K of F = -K z for the linearised car (k_n = 0) and the weights; throws
/// ConfigError when the Riccati equation has no stabilising solution.
std::array<double, 4> lqr_gain(const VehicleParams& v, const LqrParams& p);

class LqrController final : public Controller {
 public:
  LqrController(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a);
  std::string name() const override { return "lqr"; }
  double command(const Measurement& m, double dt, ControllerState& s) const override;
  const std::array<double, 4>& gain() const { return k_; }

 private:
  LqrParams p_;
  std::array<double, 4> k_;
  ForceLoop loop_;
};

}  // namespace raisc
