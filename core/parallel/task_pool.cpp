#include "core/parallel/task_pool.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "core/parallel/bytes.hpp"
#include "core/parallel/interrupt.hpp"

namespace raisc {
namespace {

// Tags of a worker's result and of a worker rank's end of batch. A batch's
// messages are all received before the root arms the next one, and a
// worker cannot take a task of the next batch before it is armed, so one
// pair of tags serves every batch.
constexpr int kResult = 1, kDone = 2;
constexpr std::int64_t kNoMore = -1;
// The shared counter holds (batch << 40) | next task.
constexpr int kBatchShift = 40;
constexpr std::int64_t kTaskMask = (std::int64_t(1) << kBatchShift) - 1;
/// Distributed batches so far: every rank makes the same collective calls,
/// so every rank counts the same.
std::int64_t distributed_batches = 0;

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
  if (n > static_cast<std::size_t>(kTaskMask)) throw std::length_error("raisc: a batch of more than 2^40 tasks");
  const auto t0 = Clock::now();
  LoadReport load;
  load.threads = std::max(1, threads);
  load.ranks.assign(static_cast<std::size_t>(ranks.size()), {});
  std::mutex m;  // the root's deliveries and its load counts
  auto record = [&](std::size_t i, int rank, double s, Outcome&& o) {
    std::lock_guard<std::mutex> g(m);
    load.ranks[static_cast<std::size_t>(rank)].tasks += 1;
    load.ranks[static_cast<std::size_t>(rank)].busy_s += s;
    load.tasks.push_back({0, i, rank, s});
    deliver(i, std::move(o));
  };
  if (!ranks.distributed()) {
    std::atomic<std::size_t> next{0};
#pragma omp parallel num_threads(load.threads)
    for (;;) {
      const std::size_t i = stop.load() || interrupt_requested() ? n : next.fetch_add(1);
      if (i >= n) break;
      const auto t = Clock::now();
      Outcome o = run_one(run, i);
      record(i, 0, seconds_since(t), std::move(o));
    }
    load.batch_wall_s = {seconds_since(t0)};
    return load;
  }
  // Several ranks: every thread of every rank takes the next task from the
  // counter in the root's memory (one-sided fetch-and-add: no message to
  // the root, no wait for its CPU); the root arms the batch, workers send
  // each result as it is ready and their task count at the end.
  const std::int64_t batch = ++distributed_batches;
  const std::int64_t armed = batch << kBatchShift;
  if (ranks.root()) ranks.counter_store(armed);
  std::atomic<bool> closed{false};  // root: the hand-out was ended early (stop)
  auto take = [&]() -> std::int64_t {
    Backoff wait;
    for (;;) {
      if (ranks.root() && stop.load()) {
        if (!closed.exchange(true)) ranks.counter_store(armed | static_cast<std::int64_t>(n));
        return kNoMore;
      }
      const std::int64_t v = ranks.counter_fetch_add(1);
      if ((v >> kBatchShift) == batch) {
        const std::int64_t i = v & kTaskMask;
        return i < static_cast<std::int64_t>(n) ? i : kNoMore;
      }
      wait.pause();  // not armed yet: the root is still closing the last batch
    }
  };
  if (ranks.root()) {
    int done_ranks = 0;
    std::size_t remote_total = 0, returned = 0;
    std::mutex drain_m;
    // Takes in what the other ranks sent; true when all of it is in.
    auto drain = [&]() {
      std::lock_guard<std::mutex> g(drain_m);
      int from = 0;
      std::string msg;
      while (ranks.try_receive(-1, kResult, from, msg)) {
        ByteReader r(msg);
        Outcome o;
        const auto i = r.get<std::uint64_t>();
        o.ok = r.get<std::uint8_t>() != 0;
        const double s = r.get<double>();
        o.bytes = r.get_text();
        record(i, from, s, std::move(o));
        ++returned;
      }
      while (ranks.try_receive(-1, kDone, from, msg)) {
        remote_total += ByteReader(msg).get<std::uint64_t>();
        ++done_ranks;
      }
      return done_ranks == ranks.size() - 1 && returned == remote_total;
    };
#pragma omp parallel num_threads(load.threads)
    for (std::int64_t i = take(); i != kNoMore; i = take()) {
      const auto t = Clock::now();
      Outcome o = run_one(run, static_cast<std::size_t>(i));
      record(static_cast<std::size_t>(i), 0, seconds_since(t), std::move(o));
      drain();  // results wait in MPI's buffers while the root computes
    }
    const Backoff polite(std::chrono::microseconds(200), std::chrono::microseconds(20), std::chrono::microseconds(100));
    for (Backoff b = polite; !drain();) b.pause();
  } else {
    std::size_t count = 0;
    double busy = 0.0;
#pragma omp parallel num_threads(load.threads) reduction(+ : busy, count)
    {
      std::vector<Ranks::Pending*> sending;  // results on their way (a large one waits for the root)
      for (std::int64_t i = take(); i != kNoMore; i = take()) {
        const auto t = Clock::now();
        const Outcome o = run_one(run, static_cast<std::size_t>(i));
        const double s = seconds_since(t);
        busy += s;
        ++count;
        ByteWriter w;
        w.put<std::uint64_t>(static_cast<std::uint64_t>(i)).put<std::uint8_t>(o.ok ? 1 : 0).put<double>(s).put_text(o.bytes);
        sending.push_back(ranks.send_later(0, kResult, w.take()));
        std::erase_if(sending, [&](Ranks::Pending* p) { return ranks.send_done(p); });
      }
      for (Backoff b; !sending.empty(); b.pause())
        std::erase_if(sending, [&](Ranks::Pending* p) { return ranks.send_done(p); });
    }
    load.ranks[static_cast<std::size_t>(ranks.rank())] = {busy, count};
    ranks.send(0, kDone, ByteWriter().put<std::uint64_t>(count).take());
  }
  load.batch_wall_s = {seconds_since(t0)};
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
    t.batch += batches();
    tasks.push_back(t);
  }
  threads = o.threads;
  batch_wall_s.insert(batch_wall_s.end(), o.batch_wall_s.begin(), o.batch_wall_s.end());
}

double LoadReport::wall_s() const { return std::accumulate(batch_wall_s.begin(), batch_wall_s.end(), 0.0); }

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
  throw_if_interrupted();  // the tasks not handed out have no result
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
  throw_if_interrupted();  // the tasks not handed out have no result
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

std::vector<std::string> map_task_groups(const Ranks& ranks, std::size_t n, std::size_t group, int threads,
                                         const GroupFunction& run, LoadReport* load) {
  const std::size_t per = std::max<std::size_t>(group, 1);
  const std::size_t workers = static_cast<std::size_t>(std::max(threads, 1)) * static_cast<std::size_t>(ranks.size());
  const std::size_t G = n == 0 ? 0 : std::max((n + per - 1) / per, std::min(n, workers));
  auto first_of = [&](std::size_t k) { return n * k / G; };  // group k: [first_of(k), first_of(k + 1))
  const auto packed = map_tasks(ranks, G, threads, [&](std::size_t k) {
    const std::size_t first = first_of(k), count = first_of(k + 1) - first;
    const std::vector<std::string> items = run(first, count);
    if (items.size() != count) throw std::logic_error("map_task_groups: a group gave the wrong number of items");
    ByteWriter w;
    for (const auto& b : items) w.put_text(b);
    return w.take();
  }, load);
  std::vector<std::string> out;
  out.reserve(n);
  for (const auto& p : packed) {
    ByteReader r(p);
    while (!r.done()) out.push_back(r.get_text());
  }
  return out;
}

}  // namespace raisc
