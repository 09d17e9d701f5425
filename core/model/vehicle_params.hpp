#pragma once
// Vehicle parameters (paper Sect 2, eqs 1-2; values Sect 4.1): the quarter
// car's own fields, and for vehicle.layout half or full the body and the
// axles' corners (car_params.hpp, docs/vehicle.md).
//
// Sign convention used throughout raisc: every displacement is positive
// upwards from static equilibrium; stroke = x_b - x_w (positive = extension).
#include <string>

#include "core/config/field_registry.hpp"
#include "core/model/car_params.hpp"

namespace raisc {

struct VehicleParams {
  VehicleLayout layout = VehicleLayout::quarter;
  double sprung_mass = 342.5;        ///< m_b [kg]
  double unsprung_mass = 40.0;       ///< m_w [kg]
  double tire_stiffness = 268000.0;  ///< k_t [N/m]
  double spring_stiffness = 18000.0; ///< k_s [N/m]
  /// k_n [N/m^3], cubic spring term of eq (2). Not given by the paper;
  /// k_s/10 (numerically, in N/m^3) as in published quarter-car work.
  double spring_cubic = 1800.0;
  double damping = 1000.0;           ///< c_p [N s/m]
  double gravity = 9.81;             ///< g [m/s^2], for the static tyre load
  CarParams car;                     ///< layout half or full: the body and the corners

  /// Static tyre load F_st = (m_b + m_w) g [N] (denominator of S_c).
  double static_tire_load() const { return (sprung_mass + unsprung_mass) * gravity; }

  /// 1, 2 or 4.
  int corners() const { return corner_count(layout); }
  /// Corner i as a quarter car (layout quarter): the body mass it carries in
  /// static equilibrium (CarParams::sprung_share) on its own spring, damper
  /// and tyre. The quarter layout's corner 0 is this car itself. The model
  /// a corner's controller and estimator are designed on.
  VehicleParams corner_car(int i) const;

  /// Empty when valid; otherwise "vehicle.<field>: <rule>".
  std::string validate() const;
  /// Registers the vehicle.* keys of the current layout (path, unit,
  /// meaning): a key of another layout is not a key here.
  void describe(FieldRegistry& r);
};

}  // namespace raisc
