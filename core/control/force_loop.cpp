#include "core/control/force_loop.hpp"

#include "core/config/value_rules.hpp"

namespace raisc {

void ForceLoopParams::describe(FieldRegistry& r, const std::string& p, const std::string& limit_doc) {
  r.number(p + "force_bandwidth", force_bandwidth, "1/s", "k_f of the inner force loop");
  r.number(p + "force_limit", force_limit, "N", limit_doc);
}

std::string ForceLoopParams::validate() const {
  for (auto e : {rules::positive("controller.force_bandwidth", force_bandwidth),
                 rules::positive("controller.force_limit", force_limit)})
    if (!e.empty()) return e;
  return {};
}

ForceLoop::ForceLoop(const ActuatorParams& a, double bandwidth, double force_limit)
    : c_{bandwidth,
         force_limit,
         a.valve_coefficient(),
         a.supply_pressure,
         1.0 / a.piston_area,
         a.leakage * a.alpha,
         a.piston_area * a.piston_area * a.alpha} {}

}  // namespace raisc
