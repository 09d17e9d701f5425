#pragma once
// compare-optimizers: PSO and NLopt algorithms on the same tuning problem
// (a controller, a road class, a scenario) with the same evaluation budget
// and several tuning seeds each; one row per run and a per-optimizer
// summary. Each run is a task of the pool (core/parallel/task_pool.hpp) and
// evaluates serially, so the budget is counted per run and the results do
// not depend on the thread count.
#include <cstdint>
#include <string>
#include <vector>

#include "core/parallel/ranks.hpp"
#include "core/scenario/scenario_config.hpp"

namespace raisc {

struct OptimizerComparisonOptions {
  std::vector<std::string> optimizers;  ///< empty: pso and every wired NLopt algorithm
  int seeds = 3;                        ///< tuning seeds per optimizer
  long budget = 2000;                   ///< evaluations per run
  int swarm = 20;                       ///< PSO swarm (iterations = budget / swarm)
  int threads = 0;                      ///< runs in parallel (0: every core)
};

struct OptimizerRun {
  std::string optimizer;
  std::uint64_t seed = 0;
  double objective = 0.0;  ///< best objective [m/s^2]
  bool feasible = false;
  double violation = 0.0;
  long evaluations = 0;
  double wall_time_s = 0.0;
  std::string stop;  ///< the stop reason as text
};

/// Every (optimizer, seed) run, optimizers in the given order, seeds 1..n.
/// Throws ConfigError for a design without tuned gains or an unknown optimizer.
std::vector<OptimizerRun> compare_optimizers(const ScenarioConfig& base, const OptimizerComparisonOptions& o,
                                             const Ranks& ranks);
/// The per-run table and the per-optimizer summary (CSV with a header).
std::string optimizer_runs_csv(const ScenarioConfig& base, const std::vector<OptimizerRun>& runs);
std::string optimizer_summary_csv(const ScenarioConfig& base, const std::vector<OptimizerRun>& runs, long budget);

}  // namespace raisc
