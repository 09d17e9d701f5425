#include "core/parallel/task_pool.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "core/parallel/bytes.hpp"

namespace raisc {
namespace {

// Tags: a worker's request (with its last result), a worker rank's end of
// batch, and the root's reply to thread t of a rank (reply + t). A worker
// that has finished batch k may ask for batch k+1's work while the root
// still waits for batch k's last rank, so consecutive batches use two tag
// sets (by parity): batch k+2 cannot start before the root has closed k+1.
struct Tags {
  int request, done, reply;
};
Tags tags_of_batch(std::uint64_t batch) {
  const int odd = static_cast<int>(batch % 2);
  return {1 + 2 * odd, 2 + 2 * odd, 1000 + 1100 * odd};  // reply + thread (< 1024 threads) stays apart
}
/// Distributed batches so far: every rank makes the same collective calls,
/// so every rank counts the same.
std::uint64_t distributed_batches = 0;
constexpr std::int64_t kNoMore = -1;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// One task's outcome: its bytes, or the message of what it threw.
struct Outcome {
  bool ok = false;
  std::string bytes;
  std::exception_ptr local;  ///< the exception itself, when thrown on this rank
};

Outcome run_one(const TaskFunction& run, std::size_t i) {
  Outcome o;
  try {
    o.bytes = run(i);
    o.ok = true;
  } catch (const std::exception& e) {
    o.bytes = e.what();
    o.local = std::current_exception();
  } catch (...) {
    o.bytes = "unknown exception";
    o.local = std::current_exception();
  }
  return o;
}

/// The pool of one batch. `deliver` runs on the root for every outcome.
using Deliver = std::function<void(std::size_t, Outcome&&)>;

LoadReport run_pool(const Ranks& ranks, std::size_t n, int threads, const TaskFunction& run, const Deliver& deliver,
                    std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  LoadReport load;
  load.threads = std::max(1, threads);
  load.batches = 1;
  load.ranks.assign(static_cast<std::size_t>(ranks.size()), {});
  std::mutex m;  // the root's deliveries and its load counts
  const Tags tag = tags_of_batch(ranks.distributed() ? distributed_batches++ : 0);
  if (ranks.root()) {
    std::atomic<std::size_t> next{0};
    auto take = [&]() -> std::int64_t {
      if (stop.load()) return kNoMore;
      const std::size_t i = next.fetch_add(1);
      return i < n ? static_cast<std::int64_t>(i) : kNoMore;
    };
    auto record = [&](std::size_t i, int rank, double s, Outcome&& o) {
      std::lock_guard<std::mutex> g(m);
      load.ranks[static_cast<std::size_t>(rank)].tasks += 1;
      load.ranks[static_cast<std::size_t>(rank)].busy_s += s;
      load.tasks.push_back({0, i, rank, s});
      deliver(i, std::move(o));
    };
    std::thread dispatcher;
    if (ranks.distributed())
      dispatcher = std::thread([&] {
        // Done when every other rank has said so and every task handed to
        // them has come back (a rank's last result and its end-of-batch
        // message travel under different tags, which MPI need not order).
        int done_ranks = 0;
        std::size_t handed = 0, returned = 0;
        // The dispatcher shares a core with the root's computing thread when
        // ranks are bound to cores: it barely spins before it sleeps.
        const Backoff polite(std::chrono::microseconds(5));
        Backoff idle = polite;
        while (done_ranks < ranks.size() - 1 || returned < handed) {
          int from = 0;
          std::string msg;
          if (ranks.try_receive(-1, tag.request, from, msg)) {
            ByteReader r(msg);
            const int thread = r.get<std::int32_t>();
            if (r.get<std::uint8_t>()) {
              Outcome o;
              const auto i = r.get<std::uint64_t>();
              o.ok = r.get<std::uint8_t>() != 0;
              const double s = r.get<double>();
              o.bytes = r.get_text();
              record(i, from, s, std::move(o));
              ++returned;
            }
            if (r.get<std::uint8_t>()) {  // it wants a task
              const std::int64_t next = take();
              handed += next != kNoMore;
              ranks.send(from, tag.reply + thread, ByteWriter().put<std::int64_t>(next).take());
            }
            idle = polite;
          } else if (ranks.try_receive(-1, tag.done, from, msg)) {
            ++done_ranks;  // the rank's load is known from its results
          } else {
            idle.pause();
          }
        }
      });
#pragma omp parallel num_threads(load.threads)
    {
      for (std::int64_t i = take(); i != kNoMore; i = take()) {
        const auto t = Clock::now();
        Outcome o = run_one(run, static_cast<std::size_t>(i));
        record(static_cast<std::size_t>(i), 0, seconds_since(t), std::move(o));
      }
    }
    if (dispatcher.joinable()) dispatcher.join();
  } else {
    double busy = 0.0;
    std::size_t count = 0;
#pragma omp parallel num_threads(load.threads) reduction(+ : busy, count)
    {
      const auto thread = static_cast<std::int32_t>(omp_get_thread_num());
      // Each thread asks for its next task as it starts one (prefetch), so
      // the round trip to the root overlaps the work: one message per task,
      // the result of the last one with the request for the one after next.
      auto ask = [&](const Outcome* o, std::size_t i, double s, bool want) {
        ByteWriter w;
        w.put<std::int32_t>(thread).put<std::uint8_t>(o ? 1 : 0);
        if (o) w.put<std::uint64_t>(i).put<std::uint8_t>(o->ok ? 1 : 0).put<double>(s).put_text(o->bytes);
        w.put<std::uint8_t>(want ? 1 : 0);
        ranks.send(0, tag.request, w.take());
      };
      auto answer = [&] {
        const std::string reply = ranks.receive(0, tag.reply + thread);
        return ByteReader(reply).get<std::int64_t>();
      };
      ask(nullptr, 0, 0.0, true);
      std::int64_t cur = answer();
      if (cur != kNoMore) ask(nullptr, 0, 0.0, true);  // the next one, while this one runs
      while (cur != kNoMore) {
        const auto t = Clock::now();
        const Outcome o = run_one(run, static_cast<std::size_t>(cur));
        const double s = seconds_since(t);
        busy += s;
        ++count;
        const std::int64_t next = answer();
        ask(&o, static_cast<std::size_t>(cur), s, next != kNoMore);
        cur = next;
      }
    }
    load.ranks[static_cast<std::size_t>(ranks.rank())] = {busy, count};
    ranks.send(0, tag.done, std::string());
  }
  load.wall_s = seconds_since(t0);
  load.batch_wall_s = {load.wall_s};
  return load;
}

[[noreturn]] void rethrow(const Outcome& o) {
  if (o.local) std::rethrow_exception(o.local);
  throw std::runtime_error(o.bytes);
}

}  // namespace

void LoadReport::merge(const LoadReport& o) {
  if (ranks.size() < o.ranks.size()) ranks.resize(o.ranks.size());
  for (std::size_t r = 0; r < o.ranks.size(); ++r) {
    ranks[r].busy_s += o.ranks[r].busy_s;
    ranks[r].tasks += o.ranks[r].tasks;
  }
  for (TaskTime t : o.tasks) {
    t.batch += batches;
    tasks.push_back(t);
  }
  threads = o.threads;
  batch_wall_s.insert(batch_wall_s.end(), o.batch_wall_s.begin(), o.batch_wall_s.end());
  batches += o.batches;
  wall_s += o.wall_s;
}

double LoadReport::imbalance() const {
  if (ranks.empty()) return 1.0;
  double mx = 0.0, sum = 0.0;
  for (const auto& r : ranks) mx = std::max(mx, r.busy_s), sum += r.busy_s;
  return sum > 0.0 ? mx * static_cast<double>(ranks.size()) / sum : 1.0;
}

LoadReport run_tasks(const Ranks& ranks, std::size_t n, int threads, const TaskFunction& run,
                     const ResultFunction& on_result) {
  std::atomic<bool> stop{false};
  std::vector<Outcome> failed;  // root: tasks that threw, and on_result's own exception
  std::exception_ptr sink_error;
  const Deliver deliver = [&](std::size_t i, Outcome&& o) {
    if (stop.load()) return;
    if (!o.ok) {
      failed.push_back(std::move(o));
      failed.back().bytes += " (task " + std::to_string(i) + ")";
      stop = true;
      return;
    }
    try {
      on_result(i, o.bytes);
    } catch (...) {
      sink_error = std::current_exception();
      stop = true;
    }
  };
  LoadReport load = run_pool(ranks, n, threads, run, deliver, stop);
  if (sink_error) std::rethrow_exception(sink_error);
  if (!failed.empty()) rethrow(failed.front());
  return load;
}

std::vector<std::string> map_tasks(const Ranks& ranks, std::size_t n, int threads, const TaskFunction& run,
                                   LoadReport* load) {
  std::vector<Outcome> out(n);
  std::atomic<bool> stop{false};  // every task runs: the lowest failing index must be known
  const LoadReport l = run_pool(ranks, n, threads, run, [&](std::size_t i, Outcome&& o) { out[i] = std::move(o); }, stop);
  if (load) load->merge(l);
  if (ranks.distributed()) {
    std::string all;
    if (ranks.root()) {
      ByteWriter w;
      for (const auto& o : out) w.put<std::uint8_t>(o.ok ? 1 : 0).put_text(o.bytes);
      all = w.take();
    }
    ranks.broadcast(all);
    if (!ranks.root()) {
      ByteReader r(all);
      for (auto& o : out) {
        o.ok = r.get<std::uint8_t>() != 0;
        o.bytes = r.get_text();
      }
    }
  }
  std::vector<std::string> results(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out[i].ok) rethrow(out[i]);
    results[i] = std::move(out[i].bytes);
  }
  return results;
}

}  // namespace raisc
