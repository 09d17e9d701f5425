#include "core/control/force_loop.hpp"

namespace raisc {

ForceLoop::ForceLoop(const ActuatorParams& a, double bandwidth, double force_limit)
    : c_{bandwidth,
         force_limit,
         a.valve_coefficient(),
         a.supply_pressure,
         1.0 / a.piston_area,
         a.leakage * a.alpha,
         a.piston_area * a.piston_area * a.alpha} {}

}  // namespace raisc
