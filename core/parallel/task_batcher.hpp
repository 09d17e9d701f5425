#pragma once
// Several independent loops, each in its own thread, that hand their task
// lists to one pool together: a tuning of three road classes runs
// its three optimisers side by side, and each batch of the pool holds every
// optimiser's particles, so that the lane groups keep both cores busy (one
// swarm of 20 is a group of 16 and one of 4, and the core with the 4 then
// waits; three swarms are six such groups in one batch).
//
// Each client calls map() as it would map_tasks; the call waits until every
// client still running has called (or left), then the last one to arrive
// runs the union as one map_tasks over the pool's threads, in client order,
// and every client gets its own results (or the exception of its lowest
// failing task) back. A task's bytes do not depend on which batch or which
// position it ran in (map_tasks' contract), so each client's results are the
// ones it would get alone, and so are the files.
//
// One process only (Ranks::self()): the ranks of a distributed run must make
// their collective calls in one order, which threads in turn cannot promise.
#include <omp.h>

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/parallel/task_pool.hpp"

namespace raisc {

class TaskBatcher {
 public:
  /// `clients` loops will call map() and finally leave() (each exactly once).
  TaskBatcher(std::size_t clients, int threads, LoadReport* load = nullptr);
  TaskBatcher(const TaskBatcher&) = delete;
  TaskBatcher& operator=(const TaskBatcher&) = delete;

  /// map_tasks(Ranks::self(), n, threads, run, load) for this client, run
  /// together with the other clients' calls of the same round.
  std::vector<std::string> map(std::size_t n, const TaskFunction& run);
  /// This client makes no more calls (the others no longer wait for it).
  void leave();

 private:
  struct Request {
    std::size_t n = 0;
    const TaskFunction* run = nullptr;
    std::vector<std::string> out;
    std::exception_ptr error;
    bool done = false;
  };
  /// Runs the pending round (called with the lock held; releases it while
  /// the tasks run).
  void run_round(std::unique_lock<std::mutex>& lock);

  std::mutex m_;
  std::condition_variable cv_;
  std::size_t active_;
  int threads_;
  LoadReport* load_;
  std::vector<Request*> pending_;
};

/// run(k, batcher) for k = 0 .. n-1, each in its own thread, with one
/// TaskBatcher over `threads` (0: OpenMP's default) and `load` for their
/// evaluators; done(k, result) is called one at a time as each ends. The
/// results by index; the first exception by index is rethrown once every
/// loop has ended. One after the other, run(k, outer), for one loop, when
/// `ranks` is distributed (the batcher is one process's) or when the loops
/// already run inside an `outer` batcher.
template <class T>
std::vector<T> side_by_side(std::size_t n, const Ranks* ranks, TaskBatcher* outer, int threads, LoadReport* load,
                            const std::function<T(std::size_t, TaskBatcher*)>& run,
                            const std::function<void(std::size_t, const T&)>& done = {}) {
  std::vector<T> out(n);
  if (n < 2 || (ranks && ranks->distributed()) || outer) {
    for (std::size_t k = 0; k < n; ++k) {
      out[k] = run(k, outer);
      if (done) done(k, out[k]);
    }
    return out;
  }
  std::vector<std::exception_ptr> errors(n);
  TaskBatcher batcher(n, threads > 0 ? threads : omp_get_max_threads(), load);
  std::mutex m;
  std::vector<std::thread> loops;
  for (std::size_t k = 0; k < n; ++k)
    loops.emplace_back([&, k] {
      try {
        out[k] = run(k, &batcher);
        std::lock_guard<std::mutex> lock(m);
        if (done) done(k, out[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
      batcher.leave();
    });
  for (auto& t : loops) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace raisc
