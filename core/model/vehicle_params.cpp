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

void VehicleParams::describe(FieldRegistry& r) {
  register_numbers(r, *this,
      {{"vehicle.sprung_mass", &VehicleParams::sprung_mass, "kg", "m_b, sprung mass (eq 1)"},
       {"vehicle.unsprung_mass", &VehicleParams::unsprung_mass, "kg", "m_w, unsprung mass (eq 1)"},
       {"vehicle.tire_stiffness", &VehicleParams::tire_stiffness, "N/m", "k_t, tyre stiffness (eq 1)"},
       {"vehicle.spring_stiffness", &VehicleParams::spring_stiffness, "N/m", "k_s, linear spring rate (eq 2)"},
       {"vehicle.spring_cubic", &VehicleParams::spring_cubic, "N/m^3", "k_n, cubic spring coefficient (eq 2)"},
       {"vehicle.damping", &VehicleParams::damping, "N s/m", "c_p, damping coefficient (eq 1)"},
       {"vehicle.gravity", &VehicleParams::gravity, "m/s^2", "g, for the static tyre load of S_c"}});
}

}  // namespace raisc
