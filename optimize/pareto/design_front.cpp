#include "optimize/pareto/design_front.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/control/lqr.hpp"

namespace raisc {

const std::vector<DesignObjective>& design_objectives() {
  static const std::vector<DesignObjective> v = {
      {"rms_body_acc", "m/s^2", "RMS body acceleration, mean over the roads",
       [](const Metrics& m) { return m.rms_body_acc; }, false, FrontLimit::none,
       [](const H2Response& r) { return r.rms_body_acc; }},
      {"rms_body_acc_wk", "m/s^2", "ISO 2631-1 Wk-weighted RMS body acceleration, mean over the roads",
       [](const Metrics& m) { return m.rms_body_acc_wk; }, false, FrontLimit::none, nullptr},
      {"rms_force", "N", "RMS actuator force, mean over the roads", [](const Metrics& m) { return m.rms_force; }, false,
       FrontLimit::none, [](const H2Response& r) { return r.rms_force; }},
      {"max_abs_stroke", "m", "largest |stroke| of a run, aggregated over the roads",
       [](const Metrics& m) { return m.max_abs_stroke; }, true, FrontLimit::stroke, nullptr},
      {"max_abs_force", "N", "largest |F_a| of a run, aggregated over the roads",
       [](const Metrics& m) { return m.max_abs_force; }, true, FrontLimit::force, nullptr},
      {"max_tire_load_ratio", "-", "largest S_c of a run, aggregated over the roads",
       [](const Metrics& m) { return m.max_tire_load_ratio; }, true, FrontLimit::tire_load, nullptr},
      {"sigma3_stroke", "m", "3 x RMS stroke, mean over the roads", [](const Metrics& m) { return 3.0 * m.rms_stroke; },
       false, FrontLimit::stroke, [](const H2Response& r) { return 3.0 * r.rms_stroke; }},
      {"sigma3_tire_load_ratio", "-", "3 x RMS S_c, mean over the roads",
       [](const Metrics& m) { return 3.0 * m.rms_tire_load_ratio; }, false, FrontLimit::tire_load,
       [](const H2Response& r) { return 3.0 * r.rms_tire_load_ratio; }},
  };
  return v;
}

const DesignObjective* find_design_objective(const std::string& name) {
  for (const auto& o : design_objectives())
    if (name == o.name) return &o;
  return nullptr;
}

std::string design_objective_names() {
  std::string s;
  for (const auto& o : design_objectives()) s += (s.empty() ? "" : ", ") + std::string(o.name);
  return s;
}

std::string objectives_rule(const std::vector<std::string>& names) {
  if (names.size() < 2) return "needs at least 2 objectives (one of " + design_objective_names() + ")";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!find_design_objective(names[i]))
      return "'" + names[i] + "' is not an objective (one of " + design_objective_names() + ")";
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == names[i]) return "'" + names[i] + "' is given twice";
  }
  return {};
}

std::vector<int> kept_limits(const std::vector<std::string>& objectives) {
  std::vector<int> kept;
  for (int j = 0; j < 3; ++j) {
    bool released = false;
    for (const auto& n : objectives)
      if (const DesignObjective* o = find_design_objective(n)) released = released || static_cast<int>(o->limit) == j;
    if (!released) kept.push_back(j);
  }
  return kept;
}

const char* limit_name(int index) {
  static const char* names[] = {"stroke", "force", "tire_load"};
  return index >= 0 && index < 3 ? names[index] : "?";
}

std::vector<double> objective_values(const std::vector<Metrics>& runs, const std::vector<std::string>& names,
                                     const ConstraintAggregate& aggregate) {
  std::vector<double> out;
  for (const std::string& n : names) {
    const DesignObjective* o = find_design_objective(n);
    if (!o) throw ConfigError("objective '" + n + "': " + objectives_rule(names));
    std::vector<double> v;
    for (const Metrics& m : runs) v.push_back(o->metric(m));
    if (v.empty()) throw ConfigError("objective_values: no runs");
    double s = 0.0;
    for (double x : v) s += x;
    out.push_back(o->peak ? aggregate.apply(v) : s / static_cast<double>(v.size()));
  }
  return out;
}

DesignFrontProblem::DesignFrontProblem(TuningScenario s, std::vector<std::string> objectives)
    : tuning_(std::move(s)), objectives_(std::move(objectives)) {
  if (auto e = objectives_rule(objectives_); !e.empty()) throw ConfigError("pareto objectives: " + e);
  kept_ = kept_limits(objectives_);
}

Evaluation DesignFrontProblem::evaluate(const std::vector<double>& x) const {
  std::vector<std::string> pieces;
  for (std::size_t k = 0; k < tuning_.pieces(); ++k) pieces.push_back(tuning_.evaluate_piece(x, k));
  return combine(x, pieces);
}

Evaluation DesignFrontProblem::combine(const std::vector<double>&, const std::vector<std::string>& pieces) const {
  const GainScore gs = tuning_.score_of(pieces);
  Evaluation e;
  e.ok = gs.evaluation.ok;
  e.status = gs.evaluation.status;
  if (!e.ok) {
    e.objectives.assign(objectives_.size(), kFailedObjective);
    e.constraints.assign(std::max<std::size_t>(kept_.size(), 1), kFailedViolation);
  } else {
    e.objectives = objective_values(gs.runs, objectives_, tuning_.scenario().aggregate);
    for (int j : kept_) e.constraints.push_back(gs.evaluation.constraints.at(static_cast<std::size_t>(j)));
  }
  e.objective = e.objectives.front();
  return e;
}

}  // namespace raisc
