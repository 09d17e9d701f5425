#pragma once
// NSGA-II (Deb et al. 2002) for a multi-objective Problem, by pagmo2's
// `pagmo::nsga2` (Debian libpagmo-dev), evaluated through the project's
// BatchEvaluator: the initial population and every generation's offspring
// go to pagmo as one batch (a pagmo user-defined batch fitness evaluator),
// so their runs spread over the threads and MPI ranks like a PSO iteration,
// and the result does not depend on the thread or rank count (pagmo's
// random draws all happen on the calling thread from `seed`).
//
// Constraints. pagmo's NSGA-II takes unconstrained problems only. The
// problem's constraints enter through the fitness pagmo sees:
//   feasible x:    f_i(x)                           (the objectives)
//   infeasible x:  f_i = kInfeasibleFitness + sum_j max(0, g_j(x))   for every i
// With every feasible objective below kInfeasibleFitness, this is exactly
// Deb's constrained domination: a feasible point dominates every infeasible
// one, and of two infeasible points the one with the smaller total
// violation dominates the other (its fitness is smaller in every
// objective). A point the model could not score (Evaluation::ok false) is
// infeasible through its constraint values.
//
// The front returned is the non-dominated set of the feasible points of
// every evaluation made (an external archive), not only of the last
// population: a point found early and lost to crowding is kept.
#include <cstdint>
#include <string>
#include <vector>

#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

/// Above every feasible objective value (pagmo's fitness of an infeasible point).
inline constexpr double kInfeasibleFitness = 1e9;

struct Nsga2Options {
  int population = 40;    ///< a multiple of 4, >= 8 (pagmo's rule)
  int generations = 25;   ///< evaluations: population x (generations + 1)
  double crossover = 0.95;      ///< SBX crossover probability
  double eta_crossover = 10.0;  ///< SBX distribution index
  double mutation = 0.0;        ///< polynomial mutation probability per variable; 0: 1 / dimension
  double eta_mutation = 20.0;   ///< polynomial mutation distribution index
  std::uint64_t seed = 1;

  std::string validate() const;
};

/// One evaluated decision vector.
struct FrontPoint {
  std::vector<double> x;
  Evaluation evaluation;  ///< objectives in evaluation.objectives
};

struct ParetoResult {
  std::vector<FrontPoint> front;  ///< non-dominated feasible points, by the first objective ascending
  long evaluations = 0;
  int generations = 0;
  long feasible = 0;              ///< feasible evaluations among them
  double wall_time_s = 0.0;
};

/// Called after the initial population (generation 0) and each generation
/// with the generation, the evaluations so far and the archive's front size.
using GenerationCallback = std::function<void(int generation, long evaluations, std::size_t front_size)>;

/// pagmo's fitness of one evaluation (above).
std::vector<double> nsga2_fitness(const Evaluation& e, std::size_t objectives);

/// Runs NSGA-II on p (p.objective_count() >= 2). Throws ConfigError for bad
/// options or a single-objective problem.
ParetoResult nsga2_optimize(const Problem& p, const Nsga2Options& o, const BatchEvaluator& eval,
                            const GenerationCallback& on_generation = {});

}  // namespace raisc
