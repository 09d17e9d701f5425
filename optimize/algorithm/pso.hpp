#pragma once
// Particle swarm optimisation (global best), constrained by the
// feasibility rules of problem.hpp (no penalty), seeded, with named stop
// reasons. The swarm is evaluated one iteration at a time by the
// BatchEvaluator; every random draw happens on the calling thread in a fixed
// order, so the result does not depend on the thread count.
//
//   v <- w v + c1 r1 (p_best - x) + c2 r2 (g_best - x),  |v_d| <= vmax_d
//   x <- x + v, then the boundary rule
//   w  = inertia_start + (inertia_end - inertia_start) (k - 1)/(K - 1)
//
// Budget: `iterations` iterations of `swarm` evaluations, the first being
// the random initial swarm (20 x 100 = 2000 evaluations, as the paper).
#include <cstdint>
#include <string>

#include "optimize/algorithm/optimization_result.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"

namespace raisc {

struct PsoOptions {
  int swarm = 20;
  int iterations = 100;
  double inertia_start = 0.9;  ///< equal to inertia_end for a fixed inertia
  double inertia_end = 0.4;
  double cognitive = 1.49;     ///< c1
  double social = 1.49;        ///< c2
  double velocity_clamp = 0.2; ///< vmax as a fraction of each variable's range
  std::string boundary = "reflect";  ///< clamp | reflect | random
  int stall_iterations = 0;    ///< stop after this many without improvement (0: never)
  double stall_tolerance = 1e-6;  ///< relative improvement that resets the stall count
  double time_budget_s = 0.0;  ///< stop after this wall time (0: none)
  std::uint64_t seed = 1;

  std::string validate() const;
};

OptimizationResult pso_optimize(const Problem& p, const PsoOptions& o, const BatchEvaluator& eval,
                                const IterationCallback& on_iteration = {});

}  // namespace raisc
