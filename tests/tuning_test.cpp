// The tuning engine end to end on short scenarios: thread-count
// independence, failed runs as finite infeasible points, the database it
// writes is what simulate --gains reads.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/scenario/controller_database.hpp"
#include "optimize/tuning/tune_controller.hpp"
#include "studies/workflow/tune_workflow.hpp"

using namespace raisc;

namespace {
ScenarioConfig short_scenario(const std::string& type) {
  ScenarioConfig c;
  c.controller.type = type;
  c.road.road_class = "B";
  c.simulation.duration = 1.5;
  c.simulation.settle_time = 0.5;
  return c;
}
/// A small tuning: a swarm of 6, 2 tuning realisations.
TuneOptions small_tuning(const char* optimizer, int iterations, int held_out, std::uint64_t seed, int threads) {
  TuneOptions o;
  o.optimizer = optimizer;
  o.pso.swarm = 6;
  o.pso.iterations = iterations;
  o.realisations = 2;
  o.held_out = held_out;
  o.seed = seed;
  o.threads = threads;
  return o;
}
}  // namespace

TEST_CASE("tuning a short scenario is identical for 1 and 2 threads", "[tuning]") {
  for (const char* optimizer : {"pso", "nlopt:GN_ISRES"}) {
    TuneOptions o = small_tuning(optimizer, 4, 1, 3, 1);
    const TunedSet a = tune_controller(short_scenario("hosm"), o);
    o.threads = 2;
    const TunedSet b = tune_controller(short_scenario("hosm"), o);
    INFO(optimizer);
    CHECK(a.gains == b.gains);
    CHECK(a.tuning.evaluation.objective == b.tuning.evaluation.objective);
    CHECK(a.held_out.evaluation.objective == b.held_out.evaluation.objective);
    CHECK(a.result.evaluations == 24);
    for (std::size_t i = 0; i < a.gains.size(); ++i) {
      CHECK(a.gains[i] >= HosmParams::gain_ranges()[i].lo);
      CHECK(a.gains[i] <= HosmParams::gain_ranges()[i].hi);
    }
    REQUIRE(a.tuning_seeds.size() == 2);
    CHECK(a.tuning_seeds[0] != a.held_out_seeds[0]);
  }
}

TEST_CASE("a diverged run is infeasible with a finite worst fitness", "[tuning]") {
  ScenarioConfig c = short_scenario("skyhook");
  c.simulation.dt = 0.01;  // RK4 unstable on the hydraulic mode
  c.simulation.control_period = 0.01;
  TuningScenario s{c, {1}, "rms_body_acc", {}};
  const TuningProblem p(s);
  const Evaluation e = p.evaluate({2500.0, 0.0});
  CHECK_FALSE(e.ok);
  CHECK_FALSE(e.feasible());
  CHECK(e.objective == kFailedObjective);
  CHECK(std::isfinite(e.violation()));
  CHECK_THAT(e.status, Catch::StartsWith("diverged at t = "));
  // A feasible real run beats it.
  TuningScenario good{short_scenario("skyhook"), {1}, "rms_body_acc", {}};
  CHECK(better(TuningProblem(good).evaluate({2500.0, 0.0}), e));
}

TEST_CASE("constraints are g(x) <= 0 against the limits", "[tuning]") {
  TuningScenario s{short_scenario("skyhook"), {1}, "rms_body_acc", {}};
  const TuningProblem p(s);
  const GainScore g = p.score({2500.0, 0.0});
  REQUIRE(g.runs.size() == 1);
  CHECK(g.evaluation.constraints[0] == Approx(g.runs[0].max_abs_stroke / 0.08 - 1.0));
  CHECK(g.evaluation.constraints[1] == Approx(g.runs[0].max_abs_force / 1500.0 - 1.0));
  CHECK(g.evaluation.constraints[2] == Approx(g.runs[0].max_tire_load_ratio - 1.0));
  CHECK(g.evaluation.objective == Approx(g.runs[0].rms_body_acc));
  CHECK_THROWS_WITH(TuningProblem(TuningScenario{short_scenario("passive"), {1}, "rms_body_acc", {}}),
                    Catch::Contains("has no tuned gains"));
}

TEST_CASE("chance constraints: worst case and quantiles over realisations", "[tuning][robust]") {
  std::vector<double> g;
  for (int i = 20; i >= 1; --i) g.push_back(0.01 * i - 0.15);  // -0.14 .. 0.05, shuffled order irrelevant
  CHECK(ConstraintAggregate::parse("worst").apply(g) == Approx(0.05));
  // quantile:0.95 of 20: met on ceil(19) roads -> the 19th smallest.
  CHECK(ConstraintAggregate::parse("quantile:0.95").required(20) == 19);
  CHECK(ConstraintAggregate::parse("quantile:0.95").apply(g) == Approx(0.04));
  CHECK(ConstraintAggregate::parse("quantile:0.5").apply({3.0, -1.0, 2.0, 0.5}) == Approx(0.5));
  CHECK(ConstraintAggregate::parse("quantile:1").text() == "worst");
  CHECK(ConstraintAggregate::parse("quantile:0.9").text() == "quantile:0.9");
  for (const char* bad : {"quantile:0", "quantile:1.5", "quantile:", "quantile:x", "median", ""})
    CHECK_THROWS_WITH(ConstraintAggregate::parse(bad), Catch::Contains("worst or quantile:Q"));
  // Clopper-Pearson: with no violation the closed form 1 - (1 - c)^(1/m); else
  // the bound's defining property P(Binomial(m, p) <= v) = 1 - c.
  for (int m : {1, 20, 59})
    CHECK(violation_upper_bound(0, m) == Approx(1.0 - std::pow(0.05, 1.0 / m)).epsilon(1e-10));
  for (const auto& [v, m] : {std::pair{2, 20}, {5, 30}, {1, 3}}) {
    const double p = violation_upper_bound(v, m);
    double cdf = 0;
    for (int i = 0; i <= v; ++i) cdf += std::exp(std::lgamma(m + 1.0) - std::lgamma(i + 1.0) - std::lgamma(m - i + 1.0)) *
                                        std::pow(p, i) * std::pow(1 - p, m - i);
    CHECK(cdf == Approx(0.05).epsilon(1e-8));
  }
  CHECK(violation_upper_bound(4, 4) == 1.0);
  // 95 % confidence of a violation probability below 5 %: 59 clean roads.
  const int n = roads_for_confidence(0.05, 0.95);
  CHECK(std::pow(0.95, n) <= 0.05);
  CHECK(std::pow(0.95, n - 1) > 0.05);
  CHECK(n == 59);
}

TEST_CASE("the tuning problem aggregates each constraint over its realisations", "[tuning][robust]") {
  const std::vector<std::uint64_t> seeds = {11, 12, 13, 14, 15};
  ScenarioConfig base = short_scenario("skyhook");
  base.road.road_class = "C";
  // Each realisation on its own: its g_3 (S_c).
  std::vector<double> g3;
  for (auto s : seeds) {
    const GainScore one = TuningProblem(TuningScenario{base, {s}, "rms_body_acc", {}}).score({2500.0, 0.0});
    g3.push_back(one.evaluation.constraints[2]);
  }
  std::vector<double> sorted = g3;
  std::sort(sorted.begin(), sorted.end());
  const auto all = [&](const char* a) {
    return TuningProblem(TuningScenario{base, seeds, "rms_body_acc", ConstraintAggregate::parse(a)}).score({2500.0, 0.0});
  };
  CHECK(all("worst").evaluation.constraints[2] == sorted[4]);
  CHECK(all("quantile:0.6").evaluation.constraints[2] == sorted[2]);  // met on ceil(3) of 5
  CHECK(all("quantile:0.2").evaluation.constraints[2] == sorted[0]);
  CHECK(sorted[0] < sorted[4]);  // the roads differ, so the aggregates do
}

TEST_CASE("sprung-mass scatter: each realisation's plant scattered from its seed, the controller designed on the nominal car", "[tuning]") {
  const ScenarioConfig c = short_scenario("skyhook");
  double lo = 2, hi = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const double f = realisation_mass_factor(seed, 0.1);
    CHECK(f == realisation_mass_factor(seed, 0.1));
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  CHECK(lo >= 0.9);
  CHECK(hi <= 1.1);
  CHECK(hi - lo > 0.18);  // the draws cover the range
  CHECK(realisation_mass_factor(7, 0.0) == 1.0);
  const TuningProblem p(TuningScenario{c, {3, 4}, "rms_body_acc", {}, 0.1});
  const std::vector<double> x = {2000.0, 300.0};
  const GainScore g = p.score(x);
  REQUIRE(g.runs.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::uint64_t seed = k == 0 ? 3 : 4;
    ScenarioConfig q = p.with_gains(x);
    const DesignModel nominal{q.vehicle, q.actuator};
    q.simulation.seed = seed;
    q.vehicle.sprung_mass *= realisation_mass_factor(seed, 0.1);
    CHECK(run_scenario(q, nullptr, nominal).result.metrics.rms_body_acc == g.runs[k].rms_body_acc);
    ScenarioConfig n = p.with_gains(x);
    n.simulation.seed = seed;
    CHECK(run_scenario(n).result.metrics.rms_body_acc != g.runs[k].rms_body_acc);
  }
  CHECK_THROWS_WITH(TuningProblem(TuningScenario{c, {3}, "rms_body_acc", {}, 0.7}), Catch::Contains("[0, 0.5]"));
}

TEST_CASE("lane evaluator: a batch's evaluations equal the scalar path's bytes, for 1 and 2 threads", "[tuning][lanes]") {
  ScenarioConfig base;
  base.controller.type = "hosm";
  base.road.road_class = "C";
  base.simulation.duration = 1.5;
  base.limits.max_force = 700.0;  // so that some particles break it
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < 3; ++k) seeds.push_back(tuning_realisation_seed(9, k));
  TuningScenario lanes{base, seeds, "rms_body_acc", ConstraintAggregate::parse("worst"), 0.1, true};
  TuningScenario scalar = lanes;
  scalar.lanes = false;
  const TuningProblem pl(lanes), ps(scalar);
  CHECK(pl.piece_group() > 1);
  CHECK(ps.piece_group() == 1);
  // 7 particles (groups padded), one beyond the gain ranges' lower edge
  // (clamped) and one whose loop breaks a limit.
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 7; ++i) xs.push_back({100.0 + 120.0 * i, 50.0 + 90.0 * i, 2.0 + 6.0 * i, 1.0 + 5.0 * i});
  xs[3] = {-5.0, 0.0, 0.0, 0.0};
  xs[5] = {1000.0, 1000.0, 50.0, 50.0};
  const auto reference = BatchEvaluator(1).evaluate(ps, xs);
  for (int threads : {1, 2}) {
    const auto got = BatchEvaluator(threads).evaluate(pl, xs);
    REQUIRE(got.size() == reference.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      INFO("particle " << i << ", " << threads << " threads: " << reference[i].status);
      CHECK(evaluation_bytes(got[i]) == evaluation_bytes(reference[i]));
    }
  }
  // One decision vector's pieces (the final scores) alike.
  CHECK(BatchEvaluator(2).pieces(pl, xs[0]) == BatchEvaluator(1).pieces(ps, xs[0]));
  int infeasible = 0;
  for (const auto& e : reference) infeasible += !e.feasible();
  CHECK(infeasible >= 1);
  CHECK(infeasible < static_cast<int>(xs.size()));
}

TEST_CASE("roads tuned side by side (one batcher) give each road's one-by-one result", "[tuning]") {
  for (const char* optimizer : {"pso", "nlopt:GN_ISRES"})
    for (int threads : {1, 2}) {
      const TuneOptions o = small_tuning(optimizer, 3, 2, 5, threads);
      const ScenarioConfig base = short_scenario("hosm");
      const std::vector<std::string> roads = {"A", "C", "E"};
      std::vector<std::size_t> order;
      std::vector<int> iterations(roads.size(), 0);
      const auto together = tune_roads(
          base, roads, o, [&](std::size_t k, const IterationRecord&, int) { ++iterations[k]; },
          [&](std::size_t k, const TunedRoad&) { order.push_back(k); });
      REQUIRE(together.size() == roads.size());
      std::sort(order.begin(), order.end());
      CHECK(order == std::vector<std::size_t>{0, 1, 2});  // each road reported once
      for (std::size_t k = 0; k < roads.size(); ++k) {
        const TunedRoad alone = tune_road(base, roads[k], o);
        INFO(optimizer << ", " << threads << " threads, road " << roads[k]);
        CHECK(together[k].road == roads[k]);
        CHECK(together[k].table_row == alone.table_row);
        CHECK(together[k].log_rows == alone.log_rows);
        CHECK(together[k].gains_rows == alone.gains_rows);
        CHECK(iterations[k] > 0);
      }
    }
  // A road that cannot be tuned fails the call; the others do not wait for it forever.
  TuneOptions o;
  o.pso.swarm = 4;
  o.pso.iterations = 2;
  o.threads = 2;
  ScenarioConfig bad = short_scenario("hosm");
  CHECK_THROWS_AS(tune_roads(bad, {"A", "Z"}, o), ConfigError);
}
