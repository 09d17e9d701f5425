#include "core/model/vehicle_params.hpp"

#include "core/config/value_rules.hpp"

namespace raisc {

using rules::non_negative;
using rules::positive;

std::string VehicleParams::validate() const {
  for (auto e : {positive("vehicle.sprung_mass", sprung_mass),
                 positive("vehicle.unsprung_mass", unsprung_mass),
                 positive("vehicle.tire_stiffness", tire_stiffness),
                 positive("vehicle.spring_stiffness", spring_stiffness),
                 non_negative("vehicle.spring_cubic", spring_cubic),
                 non_negative("vehicle.damping", damping),
                 positive("vehicle.gravity", gravity)})
    if (!e.empty()) return e;
  return {};
}

}  // namespace raisc
