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

/// Why an optimiser stopped, printed by name (to_string).
enum class StopReason { max_iterations, stall, time_budget, max_evaluations, converged, failure };
const char* to_string(StopReason r);

struct OptimizationResult {
  std::vector<double> x;   ///< best point found
  Evaluation best;         ///< its evaluation
  long evaluations = 0;
  int iterations = 0;
  std::string algorithm;   ///< "pso" or "nlopt:NAME"
  StopReason stop_reason = StopReason::max_iterations;
  std::string stop_detail; ///< what the algorithm said (a failure's message), "" if nothing
  int restarts = 0;        ///< NLopt local algorithms: restarts from the best point
  /// to_string(stop_reason), with the detail and restarts in brackets.
  std::string stop_text() const;
  double wall_time_s = 0.0;
  std::vector<IterationRecord> log;
};

/// Called after each iteration (progress display); may be empty.
using IterationCallback = std::function<void(const IterationRecord&, int max_iterations)>;

}  // namespace raisc
