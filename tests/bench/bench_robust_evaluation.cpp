// Benchmark (issue 15): the cost of one robust evaluation (one gain set on
// N road realisations, its pieces spread over the threads by the batch
// evaluator, the constraints aggregated) against N single evaluations (one
// realisation each, the paper's method) of the same roads, in one run.
// Usage: bench_robust_evaluation [N] [seconds per road] [threads]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/tuning_problem.hpp"

using namespace raisc;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  if (n < 1 || n > 1000 || !(seconds > 0 && seconds <= 100)) {
    std::fprintf(stderr, "usage: bench_robust_evaluation [N 1..1000] [seconds 0..100] [threads]\n");
    return 2;
  }
  ScenarioConfig base;
  base.controller.type = "hosm";
  base.road.road_class = "C";
  base.simulation.duration = seconds;
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < n; ++k) seeds.push_back(tuning_realisation_seed(1, k));
  const std::vector<double> x = {500.0, 500.0, 10.0, 10.0};
  const BatchEvaluator eval(threads);
  auto time = [](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // One robust evaluation: N pieces over the threads, then combined.
  const TuningProblem robust(TuningScenario{base, seeds, "rms_body_acc", ConstraintAggregate::parse("quantile:0.9")});
  Evaluation r;
  const double t_robust = time([&] { r = robust.combine(x, eval.pieces(robust, x)); });
  // N single evaluations of the same roads, one after the other (each is one piece).
  double t_single = 0, sum = 0;
  for (auto s : seeds) {
    const TuningProblem one(TuningScenario{base, {s}, "rms_body_acc", {}});
    t_single += time([&] { sum += one.combine(x, eval.pieces(one, x)).objective; });
  }
  std::printf("robust evaluation (N = %d roads of %.0f s, pieces over the threads): %.3f s; %d single evaluations: %.3f s; "
              "ratio %.2f; objectives %.6g and %.6g (the same roads)\n",
              n, seconds, t_robust, n, t_single, t_robust / t_single, r.objective, sum / n);
  return 0;
}
