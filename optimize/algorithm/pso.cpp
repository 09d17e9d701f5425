#include "optimize/algorithm/pso.hpp"

#include "core/config/work_limits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/config/config_error.hpp"
#include "core/random/rng.hpp"

namespace raisc {

std::string PsoOptions::validate() const {
  if (swarm < 2) return "pso.swarm = " + std::to_string(swarm) + ": must be >= 2";
  if (auto e = work_limit_message("pso.swarm", swarm, kMaxSwarm); !e.empty()) return e;
  if (iterations < 1) return "pso.iterations = " + std::to_string(iterations) + ": must be >= 1";
  if (auto e = work_limit_message("pso.iterations", iterations, kMaxIterations); !e.empty()) return e;
  if (!(inertia_start >= 0 && inertia_start < 2 && inertia_end >= 0 && inertia_end < 2))
    return "pso.inertia: must lie in [0, 2)";
  if (!(cognitive >= 0 && social >= 0)) return "pso.cognitive, pso.social: must be >= 0";
  if (!(velocity_clamp > 0 && velocity_clamp <= 1)) return "pso.velocity_clamp: must be in (0, 1]";
  if (boundary != "clamp" && boundary != "reflect" && boundary != "random")
    return "pso.boundary = " + boundary + ": must be one of clamp, reflect, random";
  if (stall_iterations < 0) return "pso.stall_iterations: must be >= 0";
  if (!(stall_tolerance >= 0)) return "pso.stall_tolerance: must be >= 0";
  if (!(time_budget_s >= 0)) return "pso.time_budget_s: must be >= 0";
  return {};
}

namespace {

bool improved(const Evaluation& now, const Evaluation& before, double tol) {
  if (!better(now, before)) return false;
  if (now.feasible() && before.feasible())
    return before.objective - now.objective > tol * std::max(1.0, std::abs(before.objective));
  if (now.feasible()) return true;
  return before.violation() - now.violation() > tol * std::max(1.0, before.violation());
}

}  // namespace

OptimizationResult pso_optimize(const Problem& p, const PsoOptions& o, const BatchEvaluator& eval,
                                const IterationCallback& on_iteration) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const std::size_t n = p.dimension(), m = static_cast<std::size_t>(o.swarm);
  const auto lo = p.lower_bounds(), hi = p.upper_bounds();
  std::vector<double> vmax(n);
  for (std::size_t d = 0; d < n; ++d) vmax[d] = o.velocity_clamp * (hi[d] - lo[d]);

  Rng rng(derive_seed(o.seed, "pso"));
  std::vector<std::vector<double>> x(m, std::vector<double>(n)), v = x;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t d = 0; d < n; ++d) {
      x[i][d] = rng.uniform(lo[d], hi[d]);
      v[i][d] = rng.uniform(-vmax[d], vmax[d]);
    }

  OptimizationResult r;
  r.algorithm = "pso";
  auto evals = eval.evaluate(p, x);
  r.evaluations = static_cast<long>(m);
  std::vector<std::vector<double>> pbest = x;
  std::vector<Evaluation> pbest_eval = evals;
  std::size_t g = 0;
  for (std::size_t i = 1; i < m; ++i)
    if (better(evals[i], evals[g])) g = i;
  std::vector<double> gbest = x[g];
  Evaluation gbest_eval = evals[g];

  int stall = 0;
  auto record = [&](int k, const std::vector<Evaluation>& ev) {
    IterationRecord rec;
    rec.iteration = k;
    rec.evaluations = r.evaluations;
    rec.best = gbest_eval.objective;
    rec.best_violation = gbest_eval.violation();
    double sum = 0;
    int feas = 0;
    for (const auto& e : ev) {
      sum += e.objective;
      feas += e.feasible();
    }
    rec.mean = sum / static_cast<double>(ev.size());
    rec.feasible_fraction = static_cast<double>(feas) / static_cast<double>(ev.size());
    rec.stall = stall;
    rec.elapsed_s = elapsed();
    r.log.push_back(rec);
    if (on_iteration) on_iteration(rec, o.iterations);
  };
  record(1, evals);
  r.stop_reason = StopReason::max_iterations;
  int k = 1;
  for (k = 2; k <= o.iterations; ++k) {
    if (o.time_budget_s > 0 && eval.agree(elapsed() >= o.time_budget_s)) {
      r.stop_reason = StopReason::time_budget;
      --k;
      break;
    }
    const double w = o.iterations > 1 ? o.inertia_start + (o.inertia_end - o.inertia_start) * (k - 2) /
                                                              std::max(1, o.iterations - 2)
                                      : o.inertia_start;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t d = 0; d < n; ++d) {
        const double r1 = rng.uniform(), r2 = rng.uniform();
        double vd = w * v[i][d] + o.cognitive * r1 * (pbest[i][d] - x[i][d]) + o.social * r2 * (gbest[d] - x[i][d]);
        vd = std::clamp(vd, -vmax[d], vmax[d]);
        double xd = x[i][d] + vd;
        if (xd < lo[d] || xd > hi[d]) {
          if (o.boundary == "clamp") {
            xd = std::clamp(xd, lo[d], hi[d]);
            vd = 0.0;
          } else if (o.boundary == "reflect") {
            xd = xd < lo[d] ? lo[d] + (lo[d] - xd) : hi[d] - (xd - hi[d]);
            xd = std::clamp(xd, lo[d], hi[d]);
            vd = -vd;
          } else {
            xd = rng.uniform(lo[d], hi[d]);
          }
        }
        v[i][d] = vd;
        x[i][d] = xd;
      }
    evals = eval.evaluate(p, x);
    r.evaluations += static_cast<long>(m);
    const Evaluation before = gbest_eval;
    for (std::size_t i = 0; i < m; ++i) {
      if (better(evals[i], pbest_eval[i])) {
        pbest[i] = x[i];
        pbest_eval[i] = evals[i];
      }
      if (better(evals[i], gbest_eval)) {
        gbest = x[i];
        gbest_eval = evals[i];
      }
    }
    stall = improved(gbest_eval, before, o.stall_tolerance) ? 0 : stall + 1;
    record(k, evals);
    if (o.stall_iterations > 0 && stall >= o.stall_iterations) {
      r.stop_reason = StopReason::stall;
      break;
    }
  }
  r.iterations = std::min(k, o.iterations);
  r.x = gbest;
  r.best = gbest_eval;
  r.wall_time_s = elapsed();
  return r;
}

}  // namespace raisc
