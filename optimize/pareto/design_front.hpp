#pragma once
// The multi-objective form of the tuning problem (docs/tuning.md "Pareto
// fronts"): a design's gains against two or more closed-loop objectives at
// once, over the same road realisations and limits as the tuning problem
// (optimize/tuning/tuning_problem.hpp), for NSGA-II
// (optimize/algorithm/nsga2.hpp).
//
// Objectives (one table, design_objectives(); all minimised):
//   rms_body_acc, rms_body_acc_wk [m/s^2]  mean over the realisations
//   rms_force [N]                          mean over the realisations
//   max_abs_stroke [m], max_abs_force [N], max_tire_load_ratio [-]
//                                          each realisation's maximum, then
//                                          the tuning's aggregate over them
//                                          (worst: the largest)
//   sigma3_stroke [m], sigma3_tire_load_ratio [-]
//                                          3 x the RMS, mean over the
//                                          realisations (the "3-sigma" value
//                                          the H2 reference front also has)
// Constraints: the tuning's three limits (stroke, force, S_c), except the
// limit whose quantity is an objective (a front of RMS body acceleration
// against S_c is not cut at S_c = 1; the stroke and force limits still hold).
#include <string>
#include <vector>

#include "core/scenario/sim_result.hpp"
#include "optimize/tuning/tuning_problem.hpp"

namespace raisc {

struct H2Response;

/// The tuning constraint a quantity would release (TuningProblem order).
enum class FrontLimit { none = -1, stroke = 0, force = 1, tire_load = 2 };

struct DesignObjective {
  const char* name;
  const char* unit;
  const char* doc;
  double (*metric)(const Metrics&);  ///< one realisation's value
  bool peak;                         ///< true: the aggregate over realisations; false: their mean
  FrontLimit limit;                  ///< the limit it releases as an objective
  double (*h2)(const H2Response&);   ///< its value on the linear car's stationary response; nullptr: none
};

/// Every objective a front can have, in the order above.
const std::vector<DesignObjective>& design_objectives();
/// The objective named `name`; nullptr if none.
const DesignObjective* find_design_objective(const std::string& name);
/// "rms_body_acc, ..." for messages.
std::string design_objective_names();
/// The rule `names` breaks ("" if none): >= 2 objectives, each known, none twice.
std::string objectives_rule(const std::vector<std::string>& names);

/// Indices (TuningProblem order: 0 stroke, 1 force, 2 tire_load) of the
/// limits that stay constraints beside `objectives` (valid names).
std::vector<int> kept_limits(const std::vector<std::string>& objectives);
/// "stroke", "force", "tire_load".
const char* limit_name(int index);

/// The objectives' values from a design's runs on the realisations (the
/// passive car's point is computed by the same function).
std::vector<double> objective_values(const std::vector<Metrics>& runs, const std::vector<std::string>& names,
                                     const ConstraintAggregate& aggregate);

class DesignFrontProblem final : public Problem {
 public:
  /// Throws ConfigError for a bad scenario (TuningProblem's rules) or
  /// objectives (objectives_rule).
  DesignFrontProblem(TuningScenario s, std::vector<std::string> objectives);
  std::size_t dimension() const override { return tuning_.dimension(); }
  std::vector<double> lower_bounds() const override { return tuning_.lower_bounds(); }
  std::vector<double> upper_bounds() const override { return tuning_.upper_bounds(); }
  std::vector<std::string> variable_names() const override { return tuning_.variable_names(); }
  std::size_t objective_count() const override { return objectives_.size(); }
  std::size_t constraint_count() const override { return kept_.size(); }
  Evaluation evaluate(const std::vector<double>& x) const override;
  std::size_t pieces() const override { return tuning_.pieces(); }
  std::string evaluate_piece(const std::vector<double>& x, std::size_t k) const override {
    return tuning_.evaluate_piece(x, k);
  }
  std::size_t piece_group() const override { return tuning_.piece_group(); }
  std::vector<std::string> evaluate_pieces(const std::vector<PieceRef>& refs) const override {
    return tuning_.evaluate_pieces(refs);
  }
  Evaluation combine(const std::vector<double>& x, const std::vector<std::string>& pieces) const override;

  const TuningProblem& tuning() const { return tuning_; }
  const std::vector<std::string>& objectives() const { return objectives_; }
 private:
  TuningProblem tuning_;
  std::vector<std::string> objectives_;
  std::vector<int> kept_;  ///< indices of the tuning constraints kept
};

}  // namespace raisc
