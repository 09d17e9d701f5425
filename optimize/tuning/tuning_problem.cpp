#include "optimize/tuning/tuning_problem.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"

namespace raisc {

std::uint64_t tuning_realisation_seed(std::uint64_t tune_seed, int k) {
  return derive_seed(tune_seed, "tune-realisation", static_cast<std::uint64_t>(k));
}
std::uint64_t held_out_realisation_seed(std::uint64_t tune_seed, int k) {
  return derive_seed(tune_seed, "held-out-realisation", static_cast<std::uint64_t>(k));
}

TuningProblem::TuningProblem(TuningScenario s) : s_(std::move(s)) {
  if (auto e = s_.base.validate(); !e.empty()) throw ConfigError(e);
  ranges_ = s_.base.controller.gain_ranges();
  if (ranges_.empty())
    throw ConfigError("controller.type = " + s_.base.controller.type + ": has no tuned gains");
  if (s_.seeds.empty()) throw ConfigError("tuning: needs at least one road realisation");
  if (s_.objective != "rms_body_acc" && s_.objective != "rms_body_acc_wk")
    throw ConfigError("tuning objective '" + s_.objective + "': must be rms_body_acc or rms_body_acc_wk");
}

std::vector<double> TuningProblem::lower_bounds() const {
  std::vector<double> v;
  for (const auto& r : ranges_) v.push_back(r.lo);
  return v;
}
std::vector<double> TuningProblem::upper_bounds() const {
  std::vector<double> v;
  for (const auto& r : ranges_) v.push_back(r.hi);
  return v;
}
std::vector<std::string> TuningProblem::variable_names() const {
  std::vector<std::string> v;
  for (const auto& r : ranges_) v.push_back(r.key);
  return v;
}

ScenarioConfig TuningProblem::with_gains(const std::vector<double>& x) const {
  ScenarioConfig cfg = s_.base;
  const FieldRegistry reg = cfg.registry();
  for (std::size_t i = 0; i < ranges_.size(); ++i) {
    const Field* f = reg.find("controller." + ranges_[i].key);
    if (!f) throw ConfigError("tuning: controller." + ranges_[i].key + " is not a key of " + cfg.controller.type);
    f->set(YAML::Node(std::clamp(x[i], ranges_[i].lo, ranges_[i].hi)));
  }
  return cfg;
}

GainScore TuningProblem::score(const std::vector<double>& x) const {
  GainScore out;
  Evaluation& e = out.evaluation;
  auto fail = [&](const std::string& why) {
    e.ok = false;
    e.status = why;
    e.objective = kFailedObjective;
    e.constraints.assign(3, kFailedViolation);
    return out;
  };
  ScenarioConfig cfg;
  try {
    cfg = with_gains(x);
  } catch (const ConfigError& err) {
    return fail(err.what());
  }
  double sum = 0.0, stroke = 0.0, force = 0.0, sc = 0.0;
  for (std::uint64_t seed : s_.seeds) {
    cfg.simulation.seed = seed;
    ScenarioRun run;
    try {
      run = run_scenario(cfg);
    } catch (const ConfigError& err) {
      return fail(err.what());
    }
    if (run.result.status != SimStatus::ok) {
      out.runs.push_back(run.result.metrics);
      return fail(run.result.message);
    }
    const Metrics& m = run.result.metrics;
    out.runs.push_back(m);
    sum += s_.objective == "rms_body_acc" ? m.rms_body_acc : m.rms_body_acc_wk;
    stroke = std::max(stroke, m.max_abs_stroke);
    force = std::max(force, m.max_abs_force);
    sc = std::max(sc, m.max_tire_load_ratio);
  }
  const ConstraintLimits& l = cfg.limits;
  e.objective = sum / static_cast<double>(s_.seeds.size());
  e.constraints = {stroke / l.max_stroke - 1.0, force / l.max_force - 1.0, sc / l.max_tire_load_ratio - 1.0};
  return out;
}

}  // namespace raisc
