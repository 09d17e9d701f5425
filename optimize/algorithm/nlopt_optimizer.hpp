#pragma once
// Any NLopt algorithm, by name, on the same Problem and budget as PSO.
//
// Constraints: algorithms that take inequality constraints (GN_ISRES,
// LN_COBYLA, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, GN_AGS) get g(x) <= 0 as NLopt
// constraints; the local ones without (LN_BOBYQA, LN_SBPLX, LN_NELDERMEAD)
// run inside NLopt's augmented Lagrangian (AUGLAG) with the constraints;
// the global ones without (GN_ESCH, GN_CRS2_LM, GN_DIRECT_L) minimise the
// penalised objective f(x) + penalty * violation(x). Either way the returned
// point is the best by the feasibility rules among all points evaluated.
//
// Seeded: nlopt_srand(seed) before the run (NLopt's generator is
// thread-local), and the start point of local algorithms is drawn uniformly
// in the box from the seed.
#include <cstdint>
#include <string>
#include <vector>

#include "optimize/algorithm/optimization_result.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

struct NloptOptions {
  std::string algorithm = "GN_ISRES";  ///< NLopt name without the NLOPT_ prefix
  long max_evaluations = 2000;
  std::uint64_t seed = 1;
  double time_budget_s = 0.0;  ///< 0: none
  double penalty = 1e3;        ///< weight of the violation for unconstrained algorithms
  int population = 0;          ///< 0: NLopt's default (for GN_ISRES, GN_ESCH, GN_CRS2_LM)
  int log_every = 20;          ///< evaluations per IterationRecord

  std::string validate() const;
};

/// The algorithms the tests and the comparison run.
const std::vector<std::string>& nlopt_wired_algorithms();
/// True when the algorithm takes inequality constraints natively.
bool nlopt_supports_constraints(const std::string& name);

/// Each point is evaluated through `eval` (its pieces over threads and
/// ranks). NLopt's own clock cannot be shared by ranks: a time budget on
/// several MPI ranks is refused (ConfigError).
OptimizationResult nlopt_optimize(const Problem& p, const NloptOptions& o, const IterationCallback& on_iteration = {},
                                  const BatchEvaluator& eval = BatchEvaluator(1));

}  // namespace raisc
