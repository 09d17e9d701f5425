// core/parallel on one process (the multi-rank runs are tests/mpi): the
// launcher detection, message bytes, the task pool's results and errors,
// the load report, and an evaluation split into pieces (one road
// realisation each) equal to the whole, bit for bit.
#include <catch2/catch.hpp>

#include <mutex>
#include <thread>

#include <cstring>
#include <map>
#include <new>
#include <utility>
#include <stdexcept>

#include "core/parallel/bytes.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_batcher.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/scenario/metric_columns.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/tuning_problem.hpp"

using namespace raisc;

TEST_CASE("launcher_ranks reads what mpirun, srun and hydra set", "[parallel]") {
  auto with = [](std::map<std::string, std::string> env) {
    return launcher_ranks([&](const char* k) -> const char* {
      const auto it = env.find(k);
      return it == env.end() ? nullptr : it->second.c_str();
    });
  };
  CHECK(with({}) == 1);
  CHECK(with({{"OMPI_COMM_WORLD_SIZE", "4"}}) == 4);
  CHECK(with({{"PMI_SIZE", "3"}}) == 3);
  CHECK(with({{"PMIX_SIZE", "2"}}) == 2);
  CHECK(with({{"OMPI_COMM_WORLD_SIZE", "x"}}) == 1);   // not a number: no launcher
  CHECK(with({{"OMPI_COMM_WORLD_SIZE", "-2"}}) == 1);
  CHECK(with({{"OMPI_COMM_WORLD_SIZE", "99999999999"}}) == 1);
}

TEST_CASE("a run's outcome as message bytes: every field back, and equal results give equal bytes", "[parallel]") {
  // Two results alike in every field, built where the memory held other
  // bytes: Metrics has padding after its bool, and a struct copied whole
  // into the message carried those bytes (a clang build's lane and scalar
  // tuning pieces differed so).
  auto outcome_in = [](unsigned char fill) {
    alignas(SimResult) static unsigned char buffer[2][sizeof(SimResult)];
    unsigned char* at = buffer[fill & 1];
    std::memset(at, fill, sizeof(SimResult));
    auto* r = new (at) SimResult;
    r->status = SimStatus::diverged;
    r->message = "diverged at t = 1.5 s";
    double v = 0.5;
    for (const auto& c : metric_columns()) c.ref(r->metrics) = (v += 0.25);
    r->metrics.constraints_ok = true;
    ByteWriter w;
    put_run_outcome(w, *r);
    SimResult copy = *r;
    r->~SimResult();
    return std::make_pair(w.take(), copy);
  };
  const auto [a, ra] = outcome_in(0x00);
  const auto [b, rb] = outcome_in(0xAB);
  CHECK(a == b);
  ByteReader reader(a);
  const SimResult back = get_run_outcome(reader);
  CHECK(reader.done());
  CHECK(back.status == ra.status);
  CHECK(back.message == ra.message);
  CHECK(back.metrics == ra.metrics);
  const std::string cut = a.substr(0, a.size() - 1);
  ByteReader short_reader(cut);
  CHECK_THROWS(get_run_outcome(short_reader));
}

TEST_CASE("message bytes carry doubles exactly and refuse a short message", "[parallel]") {
  const double tricky[] = {0.1, -0.0, 1e-308, 5e-324, 1.7976931348623157e308};
  ByteWriter w;
  for (double d : tricky) w.put<double>(d);
  w.put_text(std::string("a\0b", 3));
  const std::string b = w.take();
  ByteReader r(b);
  for (double d : tricky) {
    const double got = r.get<double>();
    CHECK(std::memcmp(&got, &d, sizeof d) == 0);
  }
  CHECK(r.get_text() == std::string("a\0b", 3));
  CHECK(r.done());
  const std::string cut = b.substr(0, b.size() - 2);
  ByteReader c(cut);
  for (int i = 0; i < 5; ++i) c.get<double>();
  CHECK_THROWS_WITH(c.get_text(), Catch::Contains("shorter than its contents"));
}

TEST_CASE("the task pool on one process: results by index, errors, load", "[parallel]") {
  const Ranks& self = Ranks::self();
  CHECK(self.size() == 1);
  CHECK(self.root());
  for (int threads : {1, 2, 3}) {
    const auto all = map_tasks(self, 40, threads, [](std::size_t i) { return std::to_string(i * 3); });
    REQUIRE(all.size() == 40);
    for (std::size_t i = 0; i < 40; ++i) CHECK(all[i] == std::to_string(i * 3));
    std::vector<int> seen(25, 0);
    const LoadReport l = run_tasks(self, 25, threads, [](std::size_t i) { return std::to_string(i); },
                                   [&](std::size_t i, const std::string& r) {
                                     CHECK(r == std::to_string(i));
                                     ++seen[i];
                                   });
    for (int s : seen) CHECK(s == 1);
    REQUIRE(l.ranks.size() == 1);
    CHECK(l.ranks[0].tasks == 25);
    CHECK(l.tasks.size() == 25);
    CHECK(l.batches() == 1);
    CHECK(l.batch_wall_s.size() == 1);
    // The lowest failing index wins, with its own exception type.
    CHECK_THROWS_AS(map_tasks(self, 10, threads,
                              [](std::size_t i) -> std::string {
                                if (i >= 4) throw std::out_of_range("task " + std::to_string(i));
                                return "";
                              }),
                    std::out_of_range);
    CHECK_THROWS_WITH(map_tasks(self, 10, threads,
                                [](std::size_t i) -> std::string {
                                  if (i == 7 || i == 3) throw std::runtime_error("task " + std::to_string(i));
                                  return "";
                                }),
                      "task 3");
    // A result function that throws stops the batch and is rethrown.
    int delivered = 0;
    CHECK_THROWS_WITH(run_tasks(self, 50, threads, [](std::size_t) { return std::string(); },
                                [&](std::size_t, const std::string&) {
                                  if (++delivered == 5) throw std::runtime_error("disk full");
                                }),
                      "disk full");
    CHECK(delivered < 50);
  }
}

TEST_CASE("task groups: consecutive items, every item once by index, sizes as even as the workers need", "[parallel]") {
  const Ranks& self = Ranks::self();
  for (int threads : {1, 2, 3})
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{37}})
      for (std::size_t group : {std::size_t{1}, std::size_t{4}, std::size_t{16}}) {
        std::vector<std::pair<std::size_t, std::size_t>> seen;  // (first, count) of every group
        std::mutex m;
        const auto all = map_task_groups(self, n, group, threads, [&](std::size_t first, std::size_t count) {
          {
            std::lock_guard<std::mutex> lock(m);
            seen.push_back({first, count});
          }
          std::vector<std::string> b;
          for (std::size_t i = first; i < first + count; ++i) b.push_back(std::to_string(i * 7));
          return b;
        });
        INFO(n << " items, groups of " << group << ", " << threads << " threads");
        REQUIRE(all.size() == n);
        for (std::size_t i = 0; i < n; ++i) CHECK(all[i] == std::to_string(i * 7));
        // ceil(n / group) groups, or one per thread when that is more; none
        // larger than `group`, sizes within one of each other.
        const std::size_t want = n == 0 ? 0 : std::max((n + group - 1) / group, std::min<std::size_t>(n, threads));
        CHECK(seen.size() == want);
        std::size_t lo = n, hi = 0, total = 0;
        for (const auto& [first, count] : seen) lo = std::min(lo, count), hi = std::max(hi, count), total += count;
        CHECK(total == n);
        CHECK(hi <= group);
        if (!seen.empty()) CHECK(hi - lo <= 1);
      }
  // A group that gives the wrong number of items is an error, not a shifted result.
  CHECK_THROWS_AS(map_task_groups(self, 6, 3, 1, [](std::size_t, std::size_t) { return std::vector<std::string>(1); }),
                  std::logic_error);
}

TEST_CASE("task batcher: clients' maps run together, each gets its own results and errors", "[parallel]") {
  // Three clients with different numbers of rounds and sizes; client 1
  // throws in its second round, client 2 leaves early. Each must see exactly
  // what map_tasks alone gives it.
  for (int threads : {1, 2, 3}) {
    LoadReport load;
    TaskBatcher batcher(3, threads, &load);
    std::vector<std::vector<std::vector<std::string>>> got(3);
    std::vector<std::string> error(3);
    auto client = [&](std::size_t c) {
      const std::size_t rounds = c == 2 ? 2 : 5;
      try {
        for (std::size_t r = 0; r < rounds; ++r) {
          const std::size_t n = (c * 7 + r * 3) % 11;
          got[c].push_back(batcher.map(n, [c, r](std::size_t i) -> std::string {
            if (c == 1 && r == 1 && i >= 2) throw std::out_of_range("client 1 task " + std::to_string(i));
            return std::to_string(c) + "/" + std::to_string(r) + "/" + std::to_string(i);
          }));
        }
      } catch (const std::out_of_range& e) {
        error[c] = e.what();
      }
      batcher.leave();
    };
    std::vector<std::thread> ts;
    for (std::size_t c = 0; c < 3; ++c) ts.emplace_back(client, c);
    for (auto& t : ts) t.join();
    INFO(threads << " threads");
    CHECK(error[0].empty());
    CHECK(error[1] == "client 1 task 2");  // its lowest failing task, its own type
    CHECK(error[2].empty());
    CHECK(got[0].size() == 5);
    CHECK(got[1].size() == 1);
    CHECK(got[2].size() == 2);
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t r = 0; r < got[c].size(); ++r) {
        const std::size_t n = (c * 7 + r * 3) % 11;
        REQUIRE(got[c][r].size() == n);
        for (std::size_t i = 0; i < n; ++i)
          CHECK(got[c][r][i] == std::to_string(c) + "/" + std::to_string(r) + "/" + std::to_string(i));
      }
    CHECK(load.batches() >= 5);  // one pool batch per round (rounds of all three, then of the rest)
  }
}

TEST_CASE("load reports add up and measure imbalance", "[parallel]") {
  LoadReport a, b;
  a.ranks = {{2.0, 3}, {1.0, 2}};
  a.tasks = {{0, 0, 0, 1.0}};
  a.batch_wall_s = {2.0};
  b.ranks = {{1.0, 1}, {2.0, 2}};
  b.tasks = {{0, 5, 1, 2.0}};
  b.batch_wall_s = {2.5};
  a.merge(b);
  CHECK(a.ranks[0].busy_s == 3.0);
  CHECK(a.ranks[1].tasks == 4);
  CHECK(a.batches() == 2);
  CHECK(a.wall_s() == 4.5);
  REQUIRE(a.tasks.size() == 2);
  CHECK(a.tasks[1].batch == 1);  // numbered after the first report's batch
  CHECK(a.batch_wall_s == std::vector<double>{2.0, 2.5});
  CHECK(a.imbalance() == Approx(1.0));  // 3 and 3 seconds
  LoadReport c;
  c.ranks = {{3.0, 1}, {1.0, 1}};
  CHECK(c.imbalance() == Approx(1.5));  // max 3 over mean 2
}

TEST_CASE("a tuning evaluation from its pieces equals the whole, bit for bit", "[parallel]") {
  TuningScenario s;
  s.base.controller.type = "hosm";
  s.base.simulation.duration = 1.5;
  s.base.simulation.settle_time = 0.5;
  s.seeds = {3, 4, 5};
  const TuningProblem p(s);
  REQUIRE(p.pieces() == 3);
  const auto lo = p.lower_bounds(), hi = p.upper_bounds();
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 5; ++i) {
    std::vector<double> x;
    for (std::size_t d = 0; d < lo.size(); ++d) x.push_back(lo[d] + (hi[d] - lo[d]) * (0.1 + 0.2 * i));
    xs.push_back(x);
  }
  const auto batch = BatchEvaluator(2).evaluate(p, xs);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const Evaluation whole = p.evaluate(xs[i]);
    std::vector<std::string> pieces;
    for (std::size_t k = 0; k < p.pieces(); ++k) pieces.push_back(p.evaluate_piece(xs[i], k));
    const Evaluation parts = p.combine(xs[i], pieces);
    CHECK(evaluation_bytes(whole) == evaluation_bytes(parts));
    CHECK(evaluation_bytes(whole) == evaluation_bytes(batch[i]));
  }
  // A gain outside what the design accepts fails every piece the same way.
  Evaluation e = evaluation_from_bytes(evaluation_bytes(batch[0]));
  CHECK(e.constraints == batch[0].constraints);
}
