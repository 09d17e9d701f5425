// core/parallel's task pool on however many ranks mpirun gives it
// (tests/CMakeLists.txt runs it on 1, 2 and 3): results by index on the
// root and on every rank, uneven task times, fewer tasks than ranks, a task
// that throws on some rank, and the load report. Exit 0 on every rank when
// all hold; a failure is printed with its rank and the run exits 1.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"

using namespace raisc;

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "rank %d: FAILED: %s\n", Ranks::world().rank(), what.c_str());
    ++failures;
  }
}
std::string value(std::size_t i) { return "task-" + std::to_string(i * i); }
}  // namespace

int main(int argc, char** argv) {
  ParallelSession session(argc, argv);
  const Ranks& w = Ranks::world();
  begin_collective_work();
  for (int threads : {1, 2}) {
    // Uneven tasks (every seventh is 20x longer): the dynamic hand-out.
    const std::size_t n = 60;
    std::set<std::size_t> seen;
    const LoadReport load = run_tasks(
        w, n, threads,
        [](std::size_t i) {
          std::this_thread::sleep_for(std::chrono::microseconds(i % 7 == 0 ? 4000 : 200));
          return value(i);
        },
        [&](std::size_t i, const std::string& r) {
          check(r == value(i), "run_tasks result of task " + std::to_string(i));
          check(seen.insert(i).second, "task " + std::to_string(i) + " delivered twice");
        });
    if (w.root()) {
      check(seen.size() == n, "run_tasks delivered " + std::to_string(seen.size()) + " of 60 results");
      std::size_t total = 0;
      for (const auto& r : load.ranks) total += r.tasks;
      check(total == n && load.tasks.size() == n, "load report counts every task once");
      check(static_cast<int>(load.ranks.size()) == w.size(), "load report has a line per rank");
    }
    // Every rank gets every result.
    LoadReport ml;
    const auto all = map_tasks(w, n, threads, [](std::size_t i) { return value(i); }, &ml);
    for (std::size_t i = 0; i < n; ++i) check(all[i] == value(i), "map_tasks result " + std::to_string(i));
    // Fewer tasks than ranks, and none.
    const auto two = map_tasks(w, 2, threads, [](std::size_t i) { return value(i); });
    check(two.size() == 2 && two[1] == value(1), "map_tasks with 2 tasks");
    check(map_tasks(w, 0, threads, [](std::size_t i) { return value(i); }).empty(), "map_tasks with no task");
    // A task that throws: every rank rethrows the lowest index's message.
    try {
      map_tasks(w, 20, threads, [](std::size_t i) -> std::string {
        if (i == 13 || i == 17) throw std::runtime_error("boom " + std::to_string(i));
        return value(i);
      });
      check(false, "map_tasks did not rethrow");
    } catch (const std::exception& e) {
      check(std::string(e.what()) == "boom 13", std::string("map_tasks rethrew '") + e.what() + "'");
    }
    // An exception from the root's result function stops the batch there.
    bool thrown = false;
    try {
      run_tasks(w, 30, threads, [](std::size_t i) { return value(i); },
                [](std::size_t, const std::string&) { throw std::runtime_error("journal full"); });
    } catch (const std::exception& e) {
      thrown = std::string(e.what()) == "journal full";
    }
    check(thrown == w.root(), "run_tasks rethrows the result function's error on the root only");
  }
  w.barrier();
  if (w.root() && failures == 0) std::printf("task pool on %d ranks: all checks hold\n", w.size());
  if (failures) end_run_after_error(1);  // every rank stops: one rank's failure fails the run
  return 0;
}
