#pragma once
// Four-way-valve hydraulic actuator (paper eqs 6-7, 35), written for the
// actuator force F_a = A_p P_L as in docs/derivations.md "Plant" (Merritt's model):
//
//   dF_a/dt = lambda_1(U, F_a) U - C_tp alpha F_a - A_p^2 alpha (xb_dot - xw_dot)
//   lambda_1 = A_p C_d w alpha / sqrt(rho) * sqrt(|P_s - sign(U) F_a / A_p|)
//
// (the plant keeps the sign of the pressure drop under the root, see
// QuarterCar::lambda1).
//
// U is the valve spool opening [m] (w is the orifice area gradient [m]); it
// is limited to |U| <= max_valve_opening. F_a > 0 pushes the bodies apart
// (acts +up on m_b, -down on m_w, eq 1).
#include <cmath>
#include <string>

#include "core/config/field_registry.hpp"

namespace raisc {

struct ActuatorParams {
  /// alpha = 4 beta_e / V_t [N/m^5]. The paper prints 4.515e15; the
  /// literature its model is taken from (Alleyne & Hedrick; Sun, Gao &
  /// Kaynak) uses 4.515e13, and 1e15 would put the hydraulic mode near
  /// 600 Hz. Default 4.515e13 (docs/model.md).
  double alpha = 4.515e13;
  /// C_tp, total leakage coefficient [m^5/(N s)]. Not given by the paper;
  /// alpha * C_tp = 1 1/s as in the same literature.
  double leakage = 2.215e-14;
  double supply_pressure = 1.034e7;    ///< P_s [Pa]
  double piston_area = 3.35e-4;        ///< A_p [m^2]
  double discharge_coefficient = 0.61; ///< C_d [-]
  double valve_width = 1.436e-2;       ///< w, orifice area gradient [m]
  double fluid_density = 858.0;        ///< rho [kg/m^3]
  /// Largest spool opening |U| [m]. Not in the paper: 1 mm, which with the
  /// paper's w gives ~58 L/min at full pressure drop, a servo-valve size.
  double max_valve_opening = 1.0e-3;

  /// The valve's force coefficient of eq (6)-(7) and (35), A_p C_d w alpha
  /// / sqrt(rho) [N/(s m) per sqrt(Pa)]: lambda_1 = valve_coefficient()
  /// sqrt(dp). The one home of this product (plant, force loop, controllers).
  double valve_coefficient() const {
    return piston_area * discharge_coefficient * valve_width * alpha / std::sqrt(fluid_density);
  }
  /// C_d w [m], the orifice's fitted product (the fit's Cd_w).
  double orifice_coefficient() const { return discharge_coefficient * valve_width; }

  /// Empty when valid; otherwise "actuator.<field>: <rule>".
  std::string validate() const;
  /// Registers the actuator.* keys (path, unit, meaning).
  void describe(FieldRegistry& r);
};

}  // namespace raisc
