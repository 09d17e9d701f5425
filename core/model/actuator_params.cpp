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

}  // namespace raisc
