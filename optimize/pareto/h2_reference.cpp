#include "optimize/pareto/h2_reference.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/config_error.hpp"
#include "core/control/lqr.hpp"
#include "core/control/preview_lqr.hpp"
#include "core/random/rng.hpp"
#include "core/road/road_config.hpp"
#include "optimize/pareto/design_front.hpp"

namespace raisc {

std::string h2_objectives_rule(const std::vector<std::string>& objectives) {
  std::string with;
  for (const auto& o : design_objectives())
    if (o.h2) with += (with.empty() ? "" : ", ") + std::string(o.name);
  for (const auto& n : objectives)
    if (const DesignObjective* o = find_design_objective(n); o && !o->h2)
      return "'" + n + "' has no closed form on the linear car (the h2 reference front takes " + with + ")";
  return {};
}

H2ReferenceProblem::H2ReferenceProblem(const ScenarioConfig& base, std::vector<std::string> objectives)
    : vehicle_(base.vehicle), limits_(base.limits), objectives_(std::move(objectives)),
      horizon_(base.preview.on() ? base.preview.horizon(base.road.speed()) : 0.0) {
  if (auto e = objectives_rule(objectives_); !e.empty()) throw ConfigError("pareto objectives: " + e);
  if (auto e = h2_objectives_rule(objectives_); !e.empty()) throw ConfigError("pareto objectives: " + e);
  if (base.road.type != "iso")
    throw ConfigError("road.type = " + base.road.type + ": the h2 reference front needs an ISO road (road.type: iso)");
  if (base.vehicle.layout != VehicleLayout::quarter)
    throw ConfigError(std::string("vehicle.layout = ") + to_string(base.vehicle.layout) +
                      ": the h2 reference front is the quarter car's closed form; a half or full car's is not built "
                      "(docs/vehicle.md)");
  Rng phases(0);  // the variances do not depend on them
  road_ = iso8608_harmonics(harmonic_spec(base.road, base.road.road_class.at(0)), phases);
  kept_ = kept_limits(objectives_);
}

namespace {
std::vector<double> values(const H2Response& r, const std::vector<std::string>& names) {
  std::vector<double> v;
  for (const auto& n : names) v.push_back(find_design_objective(n)->h2(r));
  return v;
}
}  // namespace

Evaluation H2ReferenceProblem::evaluate(const std::vector<double>& x) const {
  Evaluation e;
  try {
    LqrParams p;
    p.w_stroke = std::pow(10.0, x.at(0));
    p.w_tire = std::pow(10.0, x.at(1));
    p.w_force = std::pow(10.0, x.at(2));
    const H2Response r = horizon_ > 0.0 ? harmonic_preview_response(vehicle_, p, horizon_, road_)
                                        : harmonic_response(vehicle_, lqr_gain(vehicle_, p), road_);
    e.objectives = values(r, objectives_);
    const double g[3] = {3.0 * r.rms_stroke / limits_.max_stroke - 1.0, 3.0 * r.rms_force / limits_.max_force - 1.0,
                         3.0 * r.rms_tire_load_ratio / limits_.max_tire_load_ratio - 1.0};
    for (int j : kept_) e.constraints.push_back(g[j]);
  } catch (const ConfigError& err) {
    e.ok = false;
    e.status = err.what();
    e.objectives.assign(objectives_.size(), kFailedObjective);
    e.constraints.assign(std::max<std::size_t>(kept_.size(), 1), kFailedViolation);
  }
  e.objective = e.objectives.front();
  return e;
}

std::vector<double> H2ReferenceProblem::passive_point() const {
  return values(harmonic_response(vehicle_, {0.0, 0.0, 0.0, 0.0}, road_), objectives_);
}

}  // namespace raisc
