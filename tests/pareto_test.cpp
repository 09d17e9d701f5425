// Multi-objective design: non-dominated filtering and hypervolume on known
// answers, NSGA-II (pagmo2 through the batch evaluator) on ZDT1 and on a
// constrained problem with a known front, thread-count independence, the
// design front problem against its runs, the H2 reference's closed form,
// and raisc pareto end to end.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>
#include <numbers>

#include "core/control/lqr.hpp"
#include "core/random/rng.hpp"
#include "core/road/iso8608.hpp"
#include "core/road/road_config.hpp"
#include "core/scenario/run_scenario.hpp"
#include "optimize/algorithm/nsga2.hpp"
#include "optimize/algorithm/pareto_front.hpp"
#include "optimize/pareto/design_front.hpp"
#include "optimize/pareto/h2_reference.hpp"
#include "support/cli_run.hpp"

using namespace raisc;

namespace {

// ZDT1 (Zitzler, Deb, Thiele 2000): n = 30, x in [0, 1]^n,
// f1 = x1, f2 = g (1 - sqrt(f1 / g)), g = 1 + 9 sum_{i>=2} x_i / (n - 1).
// The front is g = 1: f2 = 1 - sqrt(f1), f1 in [0, 1]; its hypervolume to
// the reference (1, 1) is int_0^1 sqrt(f1) df1 = 2/3.
struct Zdt1 final : Problem {
  std::size_t n = 30;
  std::size_t dimension() const override { return n; }
  std::vector<double> lower_bounds() const override { return std::vector<double>(n, 0.0); }
  std::vector<double> upper_bounds() const override { return std::vector<double>(n, 1.0); }
  std::size_t constraint_count() const override { return 0; }
  std::size_t objective_count() const override { return 2; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    double s = 0.0;
    for (std::size_t i = 1; i < n; ++i) s += x[i];
    const double g = 1.0 + 9.0 * s / static_cast<double>(n - 1);
    Evaluation e;
    e.objectives = {x[0], g * (1.0 - std::sqrt(x[0] / g))};
    e.objective = e.objectives[0];
    return e;
  }
};

// min (x, y) on [0, 1]^2 subject to x + y >= 1 (g = 1 - x - y <= 0): the
// front is the segment x + y = 1, its hypervolume to (1, 1) is 1/2.
struct Segment final : Problem {
  std::size_t dimension() const override { return 2; }
  std::vector<double> lower_bounds() const override { return {0.0, 0.0}; }
  std::vector<double> upper_bounds() const override { return {1.0, 1.0}; }
  std::size_t constraint_count() const override { return 1; }
  std::size_t objective_count() const override { return 2; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    Evaluation e;
    e.objectives = {x[0], x[1]};
    e.objective = x[0];
    e.constraints = {1.0 - x[0] - x[1]};
    return e;
  }
};

std::vector<std::vector<double>> objectives_of(const ParetoResult& r) {
  std::vector<std::vector<double>> v;
  for (const auto& p : r.front) v.push_back(p.evaluation.objectives);
  return v;
}

}  // namespace

TEST_CASE("non-dominated filtering keeps exactly the non-dominated points, duplicates once", "[pareto]") {
  const std::vector<std::vector<double>> pts = {{1, 5}, {2, 3}, {3, 4}, {2, 3}, {4, 1}, {5, 1}, {0.5, 6}, {3, 3}};
  // (3,4) is dominated by (2,3); (5,1) by (4,1); (3,3) by (2,3); (2,3) twice.
  CHECK(non_dominated(pts) == std::vector<std::size_t>{0, 1, 4, 6});
  CHECK(dominates({1, 1}, {1, 2}));
  CHECK_FALSE(dominates({1, 2}, {1, 2}));
  CHECK_FALSE(dominates({1, 3}, {2, 2}));
  CHECK(non_dominated({}).empty());
  CHECK(non_dominated({{3, 3}}) == std::vector<std::size_t>{0});
}

TEST_CASE("hypervolume of a staircase and of points outside the reference", "[pareto]") {
  // Boxes [1,4]x[3,4], [2,4]x[2,4], [3,4]x[1,4]: 3 + 2 + 1 = 6.
  CHECK(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}) == Approx(6.0).epsilon(1e-12));
  // A point beyond the reference in one objective adds nothing; a dominated one adds nothing.
  CHECK(hypervolume({{1, 3}, {2, 2}, {3, 1}, {0.5, 5}, {2.5, 2.5}}, {4, 4}) == Approx(6.0).epsilon(1e-12));
  CHECK(hypervolume({{5, 5}}, {4, 4}) == 0.0);
  CHECK(hypervolume({}, {4, 4}) == 0.0);
  // Three objectives: one point, a box.
  CHECK(hypervolume({{1, 2, 3}}, {2, 3, 5}) == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("NSGA-II finds ZDT1's front within 1 % of its hypervolume", "[pareto]") {
  const Zdt1 p;
  Nsga2Options o;
  o.population = 100;
  o.generations = 250;
  o.seed = 11;
  const ParetoResult r = nsga2_optimize(p, o, BatchEvaluator(2));
  CHECK(r.evaluations == 100L * 251);
  const double hv = hypervolume(objectives_of(r), {1.0, 1.0});
  INFO("hypervolume " << hv << ", points " << r.front.size());
  CHECK(hv > 0.99 * 2.0 / 3.0);
  CHECK(hv <= 2.0 / 3.0 + 1e-12);
  // Every point lies on or above the true front, none far from it.
  double worst = 0.0;
  for (const auto& f : objectives_of(r)) {
    CHECK(f[1] >= 1.0 - std::sqrt(f[0]) - 1e-12);
    worst = std::max(worst, f[1] - (1.0 - std::sqrt(f[0])));
  }
  CHECK(worst < 0.05);
  CHECK(r.front.size() >= 50);
}

TEST_CASE("NSGA-II keeps to the constraints: the front of a constrained problem is its segment", "[pareto]") {
  const Segment p;
  Nsga2Options o;
  o.population = 100;
  o.generations = 200;
  o.seed = 5;
  const ParetoResult r = nsga2_optimize(p, o, BatchEvaluator(1));
  REQUIRE_FALSE(r.front.empty());
  double gap = 0.0, mean_gap = 0.0;
  for (const auto& pt : r.front) {
    CHECK(pt.evaluation.feasible());
    CHECK(pt.x[0] + pt.x[1] >= 1.0);
    gap = std::max(gap, pt.x[0] + pt.x[1] - 1.0);
    mean_gap += (pt.x[0] + pt.x[1] - 1.0) / static_cast<double>(r.front.size());
  }
  // The archive's front keeps the best point found near each end, which
  // may lie a little above the segment; the front as a whole lies on it.
  INFO("distance above the segment: mean " << mean_gap << ", largest " << gap << ", points " << r.front.size());
  CHECK(mean_gap < 0.005);  // measured 0.0019 (seed 5), hypervolume 0.4958
  CHECK(gap < 0.02);
  INFO("hypervolume " << hypervolume(objectives_of(r), {1.0, 1.0}));
  CHECK(hypervolume(objectives_of(r), {1.0, 1.0}) > 0.98 * 0.5);
  // Deb's rule in pagmo's fitness: an infeasible point is worse in every
  // objective than any feasible one, and less violation is better.
  Evaluation far, near, feasible;
  far.objectives = near.objectives = feasible.objectives = {0.5, 0.5};
  far.constraints = {0.5};
  near.constraints = {0.1};
  feasible.constraints = {0.0};
  CHECK(dominates(nsga2_fitness(feasible, 2), nsga2_fitness(near, 2)));
  CHECK(dominates(nsga2_fitness(near, 2), nsga2_fitness(far, 2)));
}

TEST_CASE("NSGA-II: the same seed gives the same front on 1 and 2 threads, another seed another", "[pareto]") {
  const Zdt1 p;
  Nsga2Options o;
  o.population = 24;
  o.generations = 20;
  o.seed = 3;
  const ParetoResult a = nsga2_optimize(p, o, BatchEvaluator(1));
  const ParetoResult b = nsga2_optimize(p, o, BatchEvaluator(2));
  REQUIRE(a.front.size() == b.front.size());
  for (std::size_t i = 0; i < a.front.size(); ++i) {
    CHECK(a.front[i].x == b.front[i].x);
    CHECK(a.front[i].evaluation.objectives == b.front[i].evaluation.objectives);
  }
  o.seed = 4;
  const ParetoResult c = nsga2_optimize(p, o, BatchEvaluator(2));
  CHECK(objectives_of(c) != objectives_of(a));
}

TEST_CASE("NSGA-II refuses bad options and single-objective problems", "[pareto]") {
  const Zdt1 p;
  Nsga2Options o;
  o.population = 10;
  CHECK_THROWS_WITH(nsga2_optimize(p, o, BatchEvaluator(1)), Catch::Contains("multiple of 4"));
  o.population = 8;
  o.crossover = 1.5;
  CHECK_THROWS_WITH(nsga2_optimize(p, o, BatchEvaluator(1)), Catch::Contains("crossover"));
}

TEST_CASE("the design front problem's objectives and constraints are its runs' metrics", "[pareto]") {
  ScenarioConfig c;
  c.controller.type = "skyhook";
  c.road.road_class = "C";
  c.simulation.duration = 1.0;
  c.simulation.settle_time = 0.2;
  const std::vector<std::uint64_t> seeds = {7, 8};
  const DesignFrontProblem p(TuningScenario{c, seeds, "rms_body_acc", ConstraintAggregate::parse("worst")},
                             {"rms_body_acc", "max_tire_load_ratio"});
  CHECK(p.objective_count() == 2);
  CHECK(p.constraint_count() == 2);  // stroke and force stay; the S_c limit is an objective
  const std::vector<double> x = {2000.0, 500.0};  // c_sky, c_ground
  const Evaluation e = p.evaluate(x);
  REQUIRE(e.ok);
  double rms = 0.0, sc = 0.0, stroke = 0.0;
  for (auto s : seeds) {
    ScenarioConfig q = p.tuning().with_gains(x);
    q.simulation.seed = s;
    const Metrics m = run_scenario(q).result.metrics;
    rms += m.rms_body_acc / 2.0;
    sc = std::max(sc, m.max_tire_load_ratio);
    stroke = std::max(stroke, m.max_abs_stroke);
  }
  CHECK(e.objectives[0] == Approx(rms).epsilon(1e-14));
  CHECK(e.objectives[1] == Approx(sc).epsilon(1e-14));
  CHECK(e.constraints[0] == Approx(stroke / c.limits.max_stroke - 1.0).epsilon(1e-14));
  // Pieces and combine (how the batch evaluator runs it) give the same bytes.
  std::vector<std::string> pieces;
  for (std::size_t k = 0; k < p.pieces(); ++k) pieces.push_back(p.evaluate_piece(x, k));
  CHECK(evaluation_bytes(p.combine(x, pieces)) == evaluation_bytes(e));
  CHECK_THROWS_WITH(DesignFrontProblem(TuningScenario{c, seeds, "rms_body_acc", {}}, {"rms_body_acc"}), Catch::Contains("at least 2"));
  CHECK_THROWS_WITH(DesignFrontProblem(TuningScenario{c, seeds, "rms_body_acc", {}}, {"rms_body_acc", "comfort"}),
                    Catch::Contains("'comfort' is not an objective"));
}

TEST_CASE("the H2 response solves the Lyapunov equation and matches a long simulation of the linear passive car", "[pareto]") {
  VehicleParams v;
  v.spring_cubic = 0.0;  // the linear car the closed form is of
  const double speed = 40.0 / 3.6;
  const double phi = iso8608_velocity_intensity(iso8608_gq0('C'), speed);
  const H2Response r = h2_response(v, {0, 0, 0, 0}, phi);
  // Exact-discretisation check: Euler-Maruyama on z' = A z + G w with a small
  // step, 400 s, seeded; the sample RMS agrees within its sampling error.
  const LinearQuarterCar c = linear_quarter_car(v);
  const double dt = 2e-5;
  Rng rng(9);
  Eigen::Vector4d z = Eigen::Vector4d::Zero();
  double acc2 = 0, st2 = 0, sc2 = 0;
  const long n = static_cast<long>(400.0 / dt), burn = static_cast<long>(5.0 / dt);
  for (long i = 0; i < n + burn; ++i) {
    const double w = rng.normal() * std::sqrt(phi / dt);
    z += dt * (c.A * z + c.G * w);
    if (i < burn) continue;
    const double a = c.Ca.dot(z);
    acc2 += a * a;
    st2 += z(0) * z(0);
    sc2 += std::pow(c.tire_load_per_deflection * z(2), 2);
  }
  INFO("h2 " << r.rms_body_acc << " " << r.rms_stroke << " " << r.rms_tire_load_ratio);
  CHECK(std::sqrt(acc2 / n) == Approx(r.rms_body_acc).epsilon(0.03));
  CHECK(std::sqrt(st2 / n) == Approx(r.rms_stroke).epsilon(0.03));
  CHECK(std::sqrt(sc2 / n) == Approx(r.rms_tire_load_ratio).epsilon(0.03));
  // LQR with a heavier tyre-load weight lowers the tyre load's RMS.
  LqrParams lo, hi;
  lo.w_tire = 0.1;
  hi.w_tire = 100.0;
  CHECK(h2_response(v, lqr_gain(v, hi), phi).rms_tire_load_ratio < h2_response(v, lqr_gain(v, lo), phi).rms_tire_load_ratio);
}

TEST_CASE("the harmonic response equals a long run of the simulator's linear passive car on its road", "[pareto]") {
  ScenarioConfig c;
  c.controller.type = "passive";
  c.road.road_class = "C";
  c.vehicle.spring_cubic = 0.0;  // the linear car
  c.simulation.duration = 60.0;
  const Metrics m = run_scenario(c).result.metrics;
  Rng phases(0);
  const H2Response r = harmonic_response(c.vehicle, {0, 0, 0, 0}, iso8608_harmonics(harmonic_spec(c.road, 'C'), phases));
  INFO("simulated " << m.rms_body_acc << " " << m.rms_stroke << " " << m.rms_tire_load_ratio << ", closed form "
                    << r.rms_body_acc << " " << r.rms_stroke << " " << r.rms_tire_load_ratio);
  CHECK(m.rms_body_acc == Approx(r.rms_body_acc).epsilon(0.02));
  CHECK(m.rms_stroke == Approx(r.rms_stroke).epsilon(0.02));
  CHECK(m.rms_tire_load_ratio == Approx(r.rms_tire_load_ratio).epsilon(0.02));
}

TEST_CASE("the H2 reference front lies below the passive point and refuses objectives without a closed form", "[pareto]") {
  ScenarioConfig c;
  c.road.road_class = "C";
  const H2ReferenceProblem p(c, {"rms_body_acc", "sigma3_tire_load_ratio"});
  Nsga2Options o;
  o.population = 40;
  o.generations = 40;
  const ParetoResult r = nsga2_optimize(p, o, BatchEvaluator(1));
  REQUIRE(r.front.size() > 10);
  const auto passive = p.passive_point();
  bool some_better = false;
  for (const auto& pt : r.front) some_better = some_better || dominates(pt.evaluation.objectives, passive);
  CHECK(some_better);
  CHECK_THROWS_WITH(H2ReferenceProblem(c, {"rms_body_acc", "max_tire_load_ratio"}), Catch::Contains("no closed form"));
}

TEST_CASE("raisc pareto writes the front, summary and log, the same bytes on 1 and 2 threads", "[pareto][cli]") {
  const auto dir = test::scratch("pareto_cli");
  const std::string run = "pareto --controller skyhook --road C --duration 1.5 --population 8 --generations 2 ";
  const std::string common = run + "--objectives rms_body_acc,max_tire_load_ratio";
  const auto a = test::raisc_cli(common + " --threads 1 --out a.csv --summary as.csv --log al.csv", dir.string());
  REQUIRE(a.code == 0);
  const auto b = test::raisc_cli(common + " --threads 2 --out b.csv --summary bs.csv --log bl.csv", dir.string());
  REQUIRE(b.code == 0);
  const std::string front = test::slurp((dir / "a.csv").string());
  CHECK(front.rfind("controller,road,point,rms_body_acc,max_tire_load_ratio,g_stroke,g_force,c_sky,c_ground\n", 0) == 0);
  CHECK(front == test::slurp((dir / "b.csv").string()));
  CHECK(test::slurp((dir / "as.csv").string()) == test::slurp((dir / "bs.csv").string()));
  CHECK(test::slurp((dir / "al.csv").string()).find("C,2,24,") != std::string::npos);
  CHECK(front.find("nan") == std::string::npos);
  // Bad input: exit 2, the rule named, nothing written.
  const auto bad = test::raisc_cli(run + "--objectives rms_body_acc,comfort --out bad.csv", dir.string());
  CHECK(bad.code == 2);
  CHECK_THAT(bad.out, Catch::Contains("'comfort' is not"));
  CHECK_FALSE(std::filesystem::exists(dir / "bad.csv"));
  // Two roads side by side (no live display): each road's rows as its own run writes them.
  const std::string any_road =
      "pareto --controller skyhook --duration 1.5 --population 8 --generations 2 --objectives "
      "rms_body_acc,max_tire_load_ratio --threads 2 ";
  const auto ab = test::raisc_cli(any_road + "--road A,C --out ac.csv --summary acs.csv --log acl.csv", dir.string());
  REQUIRE(ab.code == 0);
  const auto only_a = test::raisc_cli(any_road + "--road A --out oa.csv --summary oas.csv --log oal.csv", dir.string());
  REQUIRE(only_a.code == 0);
  auto without_header = [](const std::string& text) { return text.substr(text.find('\n') + 1); };
  for (const auto& [both, one_a, one_c] : {std::tuple{"ac.csv", "oa.csv", "a.csv"}, std::tuple{"acs.csv", "oas.csv", "as.csv"},
                                          std::tuple{"acl.csv", "oal.csv", "al.csv"}}) {
    INFO(both);
    CHECK(test::slurp((dir / both).string()) ==
          test::slurp((dir / one_a).string()) + without_header(test::slurp((dir / one_c).string())));
  }
  const auto h2 = test::raisc_cli("pareto --model h2 --road C --objectives rms_body_acc,max_abs_stroke --out h.csv", dir.string());
  CHECK(h2.code == 2);
  CHECK_THAT(h2.out, Catch::Contains("no closed form"));
}
