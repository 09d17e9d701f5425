#include "core/model/actuator_params.hpp"

#include <cmath>

#include "core/config/value_rules.hpp"

namespace raisc {

using rules::non_negative;
using rules::positive;

std::string ActuatorParams::validate() const {
  for (auto e : {positive("actuator.alpha", alpha),
                 non_negative("actuator.leakage", leakage),
                 positive("actuator.supply_pressure", supply_pressure),
                 positive("actuator.piston_area", piston_area),
                 positive("actuator.discharge_coefficient", discharge_coefficient),
                 positive("actuator.valve_width", valve_width),
                 positive("actuator.fluid_density", fluid_density),
                 positive("actuator.max_valve_opening", max_valve_opening)})
    if (!e.empty()) return e;
  if (discharge_coefficient > 1.0)
    return "actuator.discharge_coefficient = " + std::to_string(discharge_coefficient) +
           ": must be <= 1 (a discharge coefficient is a fraction)";
  return {};
}

void ActuatorParams::describe(FieldRegistry& r) {
  register_numbers(r, *this,
      {{"actuator.alpha", &ActuatorParams::alpha, "N/m^5", "alpha = 4 beta_e / V_t (eq 6-7)"},
       {"actuator.leakage", &ActuatorParams::leakage, "m^5/(N s)", "C_tp, total leakage coefficient (eq 6-7)"},
       {"actuator.supply_pressure", &ActuatorParams::supply_pressure, "Pa", "P_s, supply pressure (eq 35)"},
       {"actuator.piston_area", &ActuatorParams::piston_area, "m^2", "A_p, piston area (eq 6-7)"},
       {"actuator.discharge_coefficient", &ActuatorParams::discharge_coefficient, "-", "C_d (eq 35)"},
       {"actuator.valve_width", &ActuatorParams::valve_width, "m", "w, orifice area gradient (eq 35)"},
       {"actuator.fluid_density", &ActuatorParams::fluid_density, "kg/m^3", "rho (eq 35)"},
       {"actuator.max_valve_opening", &ActuatorParams::max_valve_opening, "m", "largest |U|, the valve command limit"}});
}

}  // namespace raisc
