// Properties every optimiser must have (PSO and every wired NLopt
// algorithm): evaluates only inside the bounds, repeats exactly under a
// seed, solves a sphere with an active inequality constraint.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <mutex>

#include "optimize/algorithm/nlopt_optimizer.hpp"
#include "optimize/algorithm/pso.hpp"

using namespace raisc;

namespace {
// min sum x_i^2 + 0.1 (x_2 - 0.3)^2  s.t.  x_0 + x_1 >= 1 (g = 1 - x_0 - x_1),
// x in [-2, 3] x [-1, 2] x [-2, 2]. Optimum x = (0.5, 0.5, 0.3/1.1 * 0.1...)
struct ConstrainedSphere final : Problem {
  mutable std::atomic<long> outside{0};
  std::size_t dimension() const override { return 3; }
  std::vector<double> lower_bounds() const override { return {-2, -1, -2}; }
  std::vector<double> upper_bounds() const override { return {3, 2, 2}; }
  std::size_t constraint_count() const override { return 1; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    const auto lo = lower_bounds(), hi = upper_bounds();
    for (std::size_t i = 0; i < 3; ++i)
      if (x[i] < lo[i] || x[i] > hi[i]) ++outside;
    Evaluation e;
    e.objective = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + 0.1 * (x[2] - 0.3) * (x[2] - 0.3);
    e.constraints = {1.0 - x[0] - x[1]};
    return e;
  }
  // x2* minimises x^2 + 0.1 (x - 0.3)^2: x = 0.03 / 1.1.
  static double optimum() {
    const double x2 = 0.03 / 1.1;
    return 0.5 + x2 * x2 + 0.1 * (x2 - 0.3) * (x2 - 0.3);
  }
};

OptimizationResult run(const std::string& algo, std::uint64_t seed, const Problem& p) {
  if (algo == "pso") {
    PsoOptions o;
    o.swarm = 30;
    o.iterations = 150;
    o.seed = seed;
    return pso_optimize(p, o, BatchEvaluator(2));
  }
  NloptOptions o;
  o.algorithm = algo;
  o.seed = seed;
  o.max_evaluations = 4000;
  return nlopt_optimize(p, o);
}

std::vector<std::string> all_algorithms() {
  std::vector<std::string> a = {"pso"};
  for (const auto& n : nlopt_wired_algorithms()) a.push_back(n);
  return a;
}
}  // namespace

TEST_CASE("every optimiser respects bounds, repeats under a seed and solves a constrained sphere", "[optimizers]") {
  for (const auto& algo : all_algorithms()) {
    INFO("algorithm " << algo);
    ConstrainedSphere p;
    const auto a = run(algo, 7, p);
    CHECK(p.outside.load() == 0);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(a.x[i] >= p.lower_bounds()[i]);
      CHECK(a.x[i] <= p.upper_bounds()[i]);
    }
    const auto b = run(algo, 7, p);
    CHECK(a.x == b.x);
    CHECK(a.evaluations == b.evaluations);
    CHECK(a.best.objective == b.best.objective);
    CHECK(a.best.violation() <= 1e-6);
    INFO("best " << a.best.objective << " at " << a.x[0] << ", " << a.x[1] << ", " << a.x[2] << " after "
                 << a.evaluations << " evaluations, stop: " << a.stop_text());
    CHECK(a.best.objective == Approx(ConstrainedSphere::optimum()).margin(2e-2));
    CHECK_FALSE(a.stop_text().empty());
    CHECK_FALSE(a.log.empty());
  }
}

TEST_CASE("PSO stops for the named reasons", "[optimizers][pso]") {
  ConstrainedSphere p;
  PsoOptions o;
  o.iterations = 1000;
  o.stall_iterations = 5;
  o.stall_tolerance = 1e-3;
  const auto r = pso_optimize(p, o, BatchEvaluator(1));
  CHECK(r.stop_reason == StopReason::stall);
  CHECK(r.iterations < 1000);
  CHECK(r.evaluations == static_cast<long>(r.iterations) * o.swarm);
  o.stall_iterations = 0;
  o.iterations = 7;
  const auto s = pso_optimize(p, o, BatchEvaluator(1));
  CHECK(s.stop_reason == StopReason::max_iterations);
  CHECK(s.evaluations == 7 * 20);
  CHECK(s.log.size() == 7);
  o.iterations = 100000;
  o.time_budget_s = 0.05;
  CHECK(pso_optimize(p, o, BatchEvaluator(1)).stop_reason == StopReason::time_budget);
}

TEST_CASE("bad optimiser options are rejected", "[optimizers]") {
  ConstrainedSphere p;
  NloptOptions o;
  o.algorithm = "GN_NOPE";
  CHECK_THROWS_WITH(nlopt_optimize(p, o), Catch::Contains("GN_NOPE") && Catch::Contains("not an NLopt algorithm"));
  o.algorithm = "LD_MMA";
  CHECK_THROWS_WITH(nlopt_optimize(p, o), Catch::Contains("needs gradients"));
  PsoOptions q;
  q.boundary = "bounce";
  CHECK_THROWS_WITH(pso_optimize(p, q, BatchEvaluator(1)), Catch::Contains("pso.boundary = bounce"));
}

TEST_CASE("feasibility rules", "[optimizers]") {
  auto point = [](double objective, double g) {
    Evaluation e;
    e.objective = objective;
    e.constraints = {g};
    return e;
  };
  const Evaluation feas = point(5.0, -1.0), feas_better = point(4.0, 0.0), infeas = point(0.1, 0.5),
                   infeas_worse = point(0.0, 2.0);
  CHECK(better(feas_better, feas));
  CHECK(better(feas, infeas));
  CHECK_FALSE(better(infeas, feas));
  CHECK(better(infeas, infeas_worse));
}
