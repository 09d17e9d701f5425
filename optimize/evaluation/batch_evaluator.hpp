#pragma once
// Evaluates N decision vectors of one Problem in parallel: every piece of
// every evaluation (Problem::pieces, e.g. one road realisation each) is a
// task of core/parallel's pool, over this process's OpenMP threads or,
// given the MPI ranks, over every rank's threads. The results are stored by
// index, so they do not depend on the thread count, the rank count or the
// schedule. The first exception (by index) is rethrown after the loop, on
// every rank.
#include <vector>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_batcher.hpp"
#include "core/parallel/task_pool.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

class BatchEvaluator {
 public:
  /// threads <= 0: OpenMP's default (all cores). `ranks`: spread each batch
  /// over these ranks (every rank must then evaluate the same batches in the
  /// same order); nullptr: this process alone. `load`, when given, adds up
  /// where the work went.
  /// `batcher`: run every map through it instead (one process; the
  /// batches of several evaluators together, core/parallel/task_batcher.hpp).
  explicit BatchEvaluator(int threads = 0, const Ranks* ranks = nullptr, LoadReport* load = nullptr,
                          TaskBatcher* batcher = nullptr)
      : threads_(threads), ranks_(ranks), load_(load), batcher_(batcher) {}
  std::vector<Evaluation> evaluate(const Problem& p, const std::vector<std::vector<double>>& xs) const;
  /// The pieces of one evaluation of x (Problem::pieces), in order.
  std::vector<std::string> pieces(const Problem& p, const std::vector<double>& x) const;
  /// Any n tasks over the same threads and ranks (map_tasks), their work
  /// added to the same load.
  std::vector<std::string> map(std::size_t n, const TaskFunction& run) const;
  int threads() const;
  /// The root's value on every rank: a decision that reads a clock (a time
  /// budget) must be the same everywhere or the ranks' batches part ways.
  bool agree(bool root_value) const { return ranks_ ? ranks_->broadcast_flag(root_value) : root_value; }
  bool distributed() const { return ranks_ && ranks_->distributed(); }

 private:
  int threads_;
  const Ranks* ranks_;
  LoadReport* load_;
  TaskBatcher* batcher_;
};

}  // namespace raisc
