#include "core/model/quarter_car.hpp"

#include "core/config/config_error.hpp"

namespace raisc {

QuarterCar::QuarterCar(const VehicleParams& vehicle, const ActuatorParams& actuator)
    : v_(vehicle), a_(actuator) {
  if (auto e = v_.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = a_.validate(); !e.empty()) throw ConfigError(e);
  ks_ = v_.spring_stiffness;
  kn_ = v_.spring_cubic;
  cp_ = v_.damping;
  kt_ = v_.tire_stiffness;
  inv_mb_ = 1.0 / v_.sprung_mass;
  inv_mw_ = 1.0 / v_.unsprung_mass;
  kt_over_fst_ = kt_ / v_.static_tire_load();
  valve_k_ = a_.valve_coefficient();
  ps_ = a_.supply_pressure;
  inv_ap_ = 1.0 / a_.piston_area;
  leak_ = a_.leakage * a_.alpha;
  hyd_k_ = a_.piston_area * a_.piston_area * a_.alpha;
}

}  // namespace raisc
