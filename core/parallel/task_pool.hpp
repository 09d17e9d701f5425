#pragma once
// Tasks 0..n-1 over every rank's OpenMP threads, handed out one at a time
// (dynamic: a long task never holds up the others). Collective: every rank
// calls with the same n and the same function. A task's result is bytes,
// computed where it ran and shipped to the root, so which rank or thread ran
// a task never changes what it gives: results are stored by index.
//
// The next task is a counter in the root's memory that every thread of
// every rank increments with MPI one-sided fetch-and-add (Ranks::
// counter_fetch_add), so no rank waits for the root's CPU to get work; each
// result is sent to the root as it is ready, and the root takes them in
// between its own tasks and at the end of the batch.
#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "core/parallel/ranks.hpp"

namespace raisc {

struct RankLoad {
  double busy_s = 0.0;     ///< seconds spent in tasks, summed over the rank's threads
  std::size_t tasks = 0;   ///< tasks the rank ran
};
struct TaskTime {
  std::size_t batch = 0;   ///< which call of the pool (LoadReport::merge numbers them)
  std::size_t task = 0;
  int rank = 0;
  double seconds = 0.0;
};

/// Where the work went: per rank busy time and count, every task's time.
/// Complete on the root; a worker knows only its own line.
struct LoadReport {
  int threads = 1;                   ///< OpenMP threads per rank
  std::vector<RankLoad> ranks;       ///< one per rank
  std::vector<TaskTime> tasks;       ///< in order of completion
  std::vector<double> batch_wall_s;  ///< one per batch
  std::size_t batches() const { return batch_wall_s.size(); }
  /// Summed over the batches.
  double wall_s() const;
  /// Adds another report (a later batch) to this one.
  void merge(const LoadReport& other);
  /// max over ranks of busy time / mean over ranks (1 = perfect balance).
  double imbalance() const;
};

using TaskFunction = std::function<std::string(std::size_t task)>;
using ResultFunction = std::function<void(std::size_t task, const std::string& result)>;

/// A process alone (not distributed) stops handing out tasks once a front
/// end requests an interrupt (core/parallel/interrupt.hpp): run_tasks,
/// map_tasks and map_task_groups then throw Interrupted.
/// Runs every task once; on the root, `on_result` sees each result once
/// (one call at a time, in order of completion). An exception from a task
/// or from on_result stops the hand-out; after the loop the root rethrows
/// the first (by task index, or on_result's), workers return.
LoadReport run_tasks(const Ranks& ranks, std::size_t n, int threads, const TaskFunction& run,
                     const ResultFunction& on_result);

/// Every result on every rank, by index. An exception from a task is
/// rethrown on every rank (the lowest index's; a task that failed on
/// another rank comes back as std::runtime_error with its message).
std::vector<std::string> map_tasks(const Ranks& ranks, std::size_t n, int threads, const TaskFunction& run,
                                   LoadReport* load = nullptr);

/// Items 0..n-1 in groups of at most `group` consecutive items, a group a
/// task of map_tasks (items that run together: closed-loop runs sharing
/// simulator lanes): run(first, count) gives items first .. first + count
/// - 1's bytes in order. ceil(n / group) groups, or one per worker (threads
/// x ranks) when that is more, their sizes as even as can be. Every item's
/// bytes on every rank, by index; as map_tasks, an item's bytes must not
/// depend on its group.
using GroupFunction = std::function<std::vector<std::string>(std::size_t first, std::size_t count)>;
std::vector<std::string> map_task_groups(const Ranks& ranks, std::size_t n, std::size_t group, int threads,
                                         const GroupFunction& run, LoadReport* load = nullptr);

}  // namespace raisc
