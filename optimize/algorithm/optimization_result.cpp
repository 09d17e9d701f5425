#include "optimize/algorithm/optimization_result.hpp"

namespace raisc {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::max_iterations: return "max_iterations";
    case StopReason::stall: return "stall";
    case StopReason::time_budget: return "time_budget";
    case StopReason::max_evaluations: return "max_evaluations";
    case StopReason::converged: return "converged";
    case StopReason::failure: return "failure";
  }
  return "unknown";
}

std::string OptimizationResult::stop_text() const {
  std::string s = to_string(stop_reason);
  if (!stop_detail.empty()) s += " (" + stop_detail + ")";
  if (restarts > 0) s += " (" + std::to_string(restarts) + " restarts)";
  return s;
}

}  // namespace raisc
