#pragma once
// What every optimiser returns, and its iteration log.
#include <functional>
#include <string>
#include <vector>

#include "optimize/problem/problem.hpp"

namespace raisc {

/// One line of the iteration display (like MATLAB's particleswarm).
struct IterationRecord {
  int iteration = 0;
  long evaluations = 0;  ///< cumulative
  double best = 0.0;     ///< best objective so far (of the best point by the feasibility rules)
  double best_violation = 0.0;
  double mean = 0.0;     ///< mean objective of this iteration's points
  double feasible_fraction = 0.0;
  int stall = 0;         ///< iterations without improvement
  double elapsed_s = 0.0;
};

struct OptimizationResult {
  std::vector<double> x;   ///< best point found
  Evaluation best;         ///< its evaluation
  long evaluations = 0;
  int iterations = 0;
  std::string algorithm;   ///< "pso" or "nlopt:NAME"
  std::string stop_reason; ///< max_iterations | stall | time_budget | max_evaluations | nlopt: ...
  double wall_time_s = 0.0;
  std::vector<IterationRecord> log;
};

/// Called after each iteration (progress display); may be empty.
using IterationCallback = std::function<void(const IterationRecord&, int max_iterations)>;

}  // namespace raisc
