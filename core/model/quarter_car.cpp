#include "core/model/quarter_car.hpp"

#include "core/config/config_error.hpp"

namespace raisc {

QuarterCar::QuarterCar(const VehicleParams& vehicle, const ActuatorParams& actuator)
    : v_(vehicle), a_(actuator) {
  if (auto e = v_.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = a_.validate(); !e.empty()) throw ConfigError(e);
  c_.ks = v_.spring_stiffness;
  c_.kn = v_.spring_cubic;
  c_.cp = v_.damping;
  c_.kt = v_.tire_stiffness;
  c_.inv_mb = 1.0 / v_.sprung_mass;
  c_.inv_mw = 1.0 / v_.unsprung_mass;
  c_.kt_over_fst = c_.kt / v_.static_tire_load();
  c_.valve_k = a_.valve_coefficient();
  c_.ps = a_.supply_pressure;
  c_.inv_ap = 1.0 / a_.piston_area;
  c_.leak = a_.leakage * a_.alpha;
  c_.hyd_k = a_.piston_area * a_.piston_area * a_.alpha;
}

}  // namespace raisc
