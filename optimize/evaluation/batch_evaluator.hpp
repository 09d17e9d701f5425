#pragma once
// Evaluates N decision vectors of one Problem in parallel (OpenMP). The
// results are stored by index, so they do not depend on the thread count or
// the schedule. No exception escapes the parallel region: the first one (by
// index) is captured and rethrown after the loop.
#include <vector>

#include "optimize/problem/problem.hpp"

namespace raisc {

class BatchEvaluator {
 public:
  /// threads <= 0: OpenMP's default (all cores).
  explicit BatchEvaluator(int threads = 0) : threads_(threads) {}
  std::vector<Evaluation> evaluate(const Problem& p, const std::vector<std::vector<double>>& xs) const;
  int threads() const;

 private:
  int threads_;
};

}  // namespace raisc
