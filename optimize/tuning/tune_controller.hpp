#pragma once
// One tuning run of the Off-line phase: a controller's gains for one road
// scenario, by PSO or an NLopt algorithm, scored afterwards on held-out
// road realisations (different seeds) against the passive car on the same
// roads.
#include <cstdint>
#include <string>
#include <vector>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_batcher.hpp"
#include "core/parallel/task_pool.hpp"
#include "optimize/algorithm/nlopt_optimizer.hpp"
#include "optimize/algorithm/pso.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/tuning_problem.hpp"

namespace raisc {

struct TuneOptions {
  std::string optimizer = "pso";  ///< pso | nlopt:NAME (e.g. nlopt:GN_ISRES)
  PsoOptions pso;                 ///< swarm, iterations, ... (seed is taken from `seed`)
  long budget = 0;                ///< NLopt evaluations; 0: pso.swarm * pso.iterations
  int realisations = 1;           ///< road realisations in the objective
  int held_out = 3;               ///< realisations for the held-out check
  /// Each constraint over the tuning realisations: worst | quantile:Q
  /// (optimize/tuning/chance_constraint.hpp).
  std::string aggregate = "worst";
  /// Relative half-width of the sprung-mass scatter over the realisations,
  /// tuning and held-out (TuningScenario::sprung_mass_scatter); 0: none.
  double sprung_mass_scatter = 0.0;
  std::string evaluator = "lanes"; ///< lanes | scalar (TuningScenario::lanes)
  std::uint64_t seed = 1;         ///< tuning seed: optimiser and realisation seeds derive from it
  int threads = 0;                ///< batch evaluation threads (PSO); 0: all cores
  std::string objective = "rms_body_acc";
  // Not keys: where the evaluations run. `ranks`: spread them over these MPI
  // ranks (every rank then runs the same tuning; nullptr: this process);
  // `load`: add up where the work went; `batcher`: hand the batches to
  // this TaskBatcher, which runs them with other tunings' (tune_roads).
  const Ranks* ranks = nullptr;
  LoadReport* load = nullptr;
  TaskBatcher* batcher = nullptr;

  std::string validate() const;
};

struct TunedSet {
  std::vector<std::string> keys;
  std::vector<double> gains;
  OptimizationResult result;
  std::vector<std::uint64_t> tuning_seeds, held_out_seeds;
  GainScore tuning;    ///< the tuned gains on the tuning realisations
  GainScore held_out;  ///< ... and on the held-out ones
  std::vector<double> passive_held_out;  ///< passive RMS body acceleration on the held-out roads
};

/// The passive car (base with controller.type passive) on the realisations
/// `seeds`, the sprung mass scattered as TuningScenario::sprung_mass_scatter,
/// the runs spread over eval's threads and ranks; one result per seed, in order.
std::vector<SimResult> passive_runs(const ScenarioConfig& base, const std::vector<std::uint64_t>& seeds, double scatter,
                                    const BatchEvaluator& eval);

/// Runs the configured optimiser on a problem.
OptimizationResult run_optimizer(const Problem& p, const TuneOptions& o, const IterationCallback& cb = {});

/// Tunes base.controller.type on base's road. Throws ConfigError for bad
/// options or configuration.
TunedSet tune_controller(const ScenarioConfig& base, const TuneOptions& o, const IterationCallback& cb = {});

}  // namespace raisc
