#include "core/control/force_loop.hpp"

#include <algorithm>
#include <cmath>

namespace raisc {

ForceLoop::ForceLoop(const ActuatorParams& a, double bandwidth, double force_limit)
    : kf_(bandwidth),
      fmax_(force_limit),
      valve_k_(a.valve_coefficient()),
      ps_(a.supply_pressure),
      inv_ap_(1.0 / a.piston_area),
      leak_(a.leakage * a.alpha),
      hyd_k_(a.piston_area * a.piston_area * a.alpha) {}

double ForceLoop::command(const Measurement& m, double f_desired) const {
  const double fd = std::clamp(f_desired, -fmax_, fmax_);
  const double n = leak_ * m.force + hyd_k_ * m.stroke_rate + kf_ * (fd - m.force);
  const double sgn = (n > 0.0) - (n < 0.0);
  const double lam = valve_k_ * std::sqrt(std::max(std::abs(ps_ - sgn * m.force * inv_ap_), 1e-3 * ps_));
  return n / lam;
}

}  // namespace raisc
