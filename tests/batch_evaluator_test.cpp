// The batch evaluator: identical results for 1 and 2 threads, exceptions
// captured inside the parallel loop and rethrown after it.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/tuning_problem.hpp"

using namespace raisc;

namespace {
struct Throwing final : Problem {
  std::size_t dimension() const override { return 1; }
  std::vector<double> lower_bounds() const override { return {0}; }
  std::vector<double> upper_bounds() const override { return {1}; }
  std::size_t constraint_count() const override { return 0; }
  Evaluation evaluate(const std::vector<double>& x) const override {
    if (x[0] > 0.5) throw std::runtime_error("boom at " + std::to_string(x[0]));
    return {x[0], {}, true, "ok", {}};
  }
};
}  // namespace

TEST_CASE("batch evaluation of a closed-loop problem is thread-count independent", "[batch]") {
  TuningScenario s;
  s.base.controller.type = "skyhook";
  s.base.simulation.duration = 2.0;
  s.seeds = {1, 2};
  const TuningProblem p(s);
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 8; ++i) xs.push_back({1000.0 + 1500.0 * i, 100.0 * i});
  const auto one = BatchEvaluator(1).evaluate(p, xs);
  const auto two = BatchEvaluator(2).evaluate(p, xs);
  REQUIRE(one.size() == two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].objective == two[i].objective);
    CHECK(one[i].constraints == two[i].constraints);
  }
  CHECK(one[0].objective != one[5].objective);
}

TEST_CASE("an exception inside the parallel loop is rethrown after it", "[batch]") {
  Throwing p;
  std::vector<std::vector<double>> xs = {{0.1}, {0.9}, {0.2}, {0.7}};
  CHECK_THROWS_WITH(BatchEvaluator(2).evaluate(p, xs), Catch::Contains("boom at 0.9"));
}
