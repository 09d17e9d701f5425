#pragma once
// The Off-line tuning problem of the paper (Sect 4.2, Table 2): the decision
// vector is a controller's tuned gains within their ranges; the objective is
// the mean over road realisations of the RMS body acceleration (or its
// ISO 2631-1 Wk-weighted version); the constraints, as g(x) <= 0, are
//   g1 = max|stroke| / limits.max_stroke - 1
//   g2 = max|F_a|   / limits.max_force - 1
//   g3 = max S_c    / limits.max_tire_load_ratio - 1
// per realisation, aggregated over the realisations as configured
// (chance_constraint.hpp: worst, the largest, by default; or a quantile). A run that diverges (or a
// gain set the design cannot be built with, e.g. an LQR without a
// stabilising solution) is infeasible: objective kFailedObjective and every
// g = kFailedViolation, with the reason in Evaluation::status.
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario_config.hpp"
#include "core/scenario/run_scenario.hpp"
#include "optimize/problem/problem.hpp"
#include "optimize/tuning/chance_constraint.hpp"

namespace raisc {

inline constexpr double kFailedObjective = 1e3;  ///< m/s^2, worse than any real run
inline constexpr double kFailedViolation = 1e3;

/// What a tuning may minimise (the mean over its realisations):
/// rms_body_acc (the quarter car's body, a half or full car's heave),
/// rms_body_acc_wk (Wk-weighted), vibration_total_value (ISO 2631-1's a_v of
/// Wk heave and We pitch and roll; the quarter car's equals its Wk value).
const std::vector<std::string>& tuning_objectives();
/// "" when `name` is one of tuning_objectives(), else "<what> <name>: must be one of ...".
std::string tuning_objective_rule(const std::string& what, const std::string& name);
/// The value of objective `name` in a run's metrics.
double objective_value(const Metrics& m, const std::string& name);

/// Seeds of the tuning realisations and of the held-out ones.
std::uint64_t tuning_realisation_seed(std::uint64_t tune_seed, int k);
std::uint64_t held_out_realisation_seed(std::uint64_t tune_seed, int k);

struct TuningScenario {
  ScenarioConfig base;               ///< controller.type selects the gains tuned
  std::vector<std::uint64_t> seeds;  ///< one run seed per road realisation
  std::string objective = "rms_body_acc";  ///< one of tuning_objectives()
  ConstraintAggregate aggregate;     ///< each constraint over the realisations (worst: their max)
  /// Parameter scatter: each realisation's plant has the sprung mass
  /// m_b (1 + s u), u uniform in [-1, 1] drawn from its seed
  /// (realisation_mass_factor); the controller stays designed on the
  /// nominal car. 0: every realisation has the nominal car.
  double sprung_mass_scatter = 0.0;
  /// Evaluate the realisations in simulator lanes (core/scenario/
  /// closed_loop.hpp), each realisation's road built once and shared by
  /// every particle; false: one scalar run per piece, each building its own
  /// road (the reference path). Both give the same bits.
  bool lanes = true;
};

/// The key `evaluator` of a tuning or a front (TuningScenario::lanes): its
/// values and its meaning, one home for both workflows.
inline const std::vector<std::string>& evaluator_names() {
  static const std::vector<std::string> v = {"lanes", "scalar"};
  return v;
}
/// TuningScenario::lanes for an `evaluator` value (lanes: the first name).
inline bool lanes_evaluator(const std::string& name) { return name == evaluator_names().front(); }
inline constexpr const char* kEvaluatorDoc =
    "how the closed-loop runs are evaluated: lanes (the closed loop in lanes, several scenarios per vector, each road "
    "realisation built once) or scalar (one run at a time, each building its road: the reference); same results";

/// The sprung-mass factor 1 + s u of the realisation with run seed `seed`
/// (u uniform in [-1, 1] from derive_seed(seed, "sprung-mass-scatter")); 1 for s = 0.
double realisation_mass_factor(std::uint64_t seed, double scatter);

/// Realisation `seed` of a configuration: run seed `seed`, the plant's
/// sprung mass scattered as above, and the model the controller is designed
/// on (`cfg` as given; nullopt when there is no scatter).
struct Realisation {
  ScenarioConfig cfg;
  std::optional<DesignModel> design;
};
Realisation realisation_of(ScenarioConfig cfg, std::uint64_t seed, double scatter);

/// The run of realisation `seed` of a configuration (realisation_of).
ScenarioRun run_realisation(ScenarioConfig cfg, std::uint64_t seed, double scatter);

/// Metrics of one gain set over the scenario's realisations.
struct GainScore {
  Evaluation evaluation;
  std::vector<Metrics> runs;  ///< one per realisation (empty when the design failed)
};

class TuningProblem final : public Problem {
 public:
  /// Throws ConfigError when the controller has no tuned gains or the
  /// scenario is invalid.
  explicit TuningProblem(TuningScenario s);
  std::size_t dimension() const override { return ranges_.size(); }
  std::vector<double> lower_bounds() const override;
  std::vector<double> upper_bounds() const override;
  std::size_t constraint_count() const override { return 3; }
  std::vector<std::string> variable_names() const override;
  Evaluation evaluate(const std::vector<double>& x) const override { return score(x).evaluation; }
  /// One piece per road realisation: its run (status, message, metrics).
  std::size_t pieces() const override { return s_.seeds.size(); }
  std::string evaluate_piece(const std::vector<double>& x, std::size_t k) const override;
  /// With TuningScenario::lanes, the lane count; else 1.
  std::size_t piece_group() const override;
  /// The pieces in simulator lanes, each realisation's road shared; the same
  /// bytes as evaluate_piece of each.
  std::vector<std::string> evaluate_pieces(const std::vector<PieceRef>& refs) const override;
  Evaluation combine(const std::vector<double>&, const std::vector<std::string>& pieces) const override {
    return score_of(pieces).evaluation;
  }

  /// The evaluation with every realisation's metrics (the realisations'
  /// runs, in order, up to the first that failed).
  GainScore score(const std::vector<double>& x) const;
  /// The same from the realisations' pieces (evaluate_piece, k = 0, 1, ...).
  GainScore score_of(const std::vector<std::string>& pieces) const;
  /// The base configuration with gains x applied.
  ScenarioConfig with_gains(const std::vector<double>& x) const;
  const TuningScenario& scenario() const { return s_; }
  const std::vector<GainRange>& ranges() const { return ranges_; }

 private:
  /// Realisation k's road, built on first use and kept (shared by every
  /// evaluation of the problem, on any thread).
  std::shared_ptr<const RoadSignal> road(std::size_t k) const;

  TuningScenario s_;
  std::vector<GainRange> ranges_;
  mutable std::mutex roads_mutex_;
  mutable std::vector<std::shared_ptr<const RoadSignal>> roads_;
};

}  // namespace raisc
