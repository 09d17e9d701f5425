#include "core/scenario/simulation_params.hpp"

#include "core/config/work_limits.hpp"

#include <cmath>
#include <sstream>

#include "core/config/value_rules.hpp"

namespace raisc {

using rules::fmt;

long SimulationParams::steps() const { return std::lround(duration / dt); }
long SimulationParams::control_every() const { return std::lround(control_period / dt); }

std::string SimulationParams::validate() const {
  if (!(std::isfinite(duration) && duration > 0.0))
    return "simulation.duration = " + fmt(duration) + ": must be a finite number > 0 s";
  if (!(std::isfinite(dt) && dt > 0.0 && dt <= 0.01))
    return "simulation.dt = " + fmt(dt) + ": must be in (0, 0.01] s";
  if (auto e = work_limit_message("steps per run (simulation.duration / simulation.dt)", duration / dt, kMaxStepsPerRun, 0,
                                  2e-7);
      !e.empty())
    return "simulation.duration = " + fmt(duration) + ": " + e;
  if (!(std::isfinite(control_period) && control_period > 0.0))
    return "simulation.control_period = " + fmt(control_period) + ": must be a finite number > 0 s";
  const double r = control_period / dt;
  if (std::lround(r) < 1 || std::abs(r - std::round(r)) > 1e-9 * r)
    return "simulation.control_period = " + fmt(control_period) +
           ": must be an integer multiple of simulation.dt = " + fmt(dt) + " s";
  if (!(std::isfinite(settle_time) && settle_time >= 0.0 && settle_time < duration))
    return "simulation.settle_time = " + fmt(settle_time) +
           ": must be >= 0 and < simulation.duration = " + fmt(duration) + " s (the first settle_time seconds are "
           "left out of the metrics: set simulation.settle_time below the duration, e.g. --set simulation.settle_time=" +
           fmt(std::isfinite(duration) && duration > 0 ? duration / 4 : 0.0) + ")";
  if (!(std::isfinite(initial_stroke) && std::abs(initial_stroke) < 1.0))
    return "simulation.initial_stroke = " + fmt(initial_stroke) + ": must be finite with |value| < 1 m";
  if (trace_decimation < 1)
    return "simulation.trace_decimation = " + std::to_string(trace_decimation) + ": must be >= 1";
  return {};
}

std::string ConstraintLimits::validate() const {
  for (auto e : {rules::positive("limits.max_stroke", max_stroke, "m"), rules::positive("limits.max_force", max_force, "N"),
                 rules::positive("limits.max_tire_load_ratio", max_tire_load_ratio)})
    if (!e.empty()) return e;
  return {};
}

}  // namespace raisc
