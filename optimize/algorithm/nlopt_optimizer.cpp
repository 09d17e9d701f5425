#include "optimize/algorithm/nlopt_optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <nlopt.hpp>

#include "core/config/config_error.hpp"
#include "core/random/rng.hpp"

namespace raisc {

const std::vector<std::string>& nlopt_wired_algorithms() {
  static const std::vector<std::string> a = {"GN_ISRES", "GN_ESCH",   "GN_CRS2_LM", "GN_DIRECT_L",
                                             "LN_COBYLA", "LN_BOBYQA", "LN_SBPLX",   "LN_NELDERMEAD"};
  return a;
}

bool nlopt_supports_constraints(const std::string& name) {
  return name == "GN_ISRES" || name == "LN_COBYLA" || name == "GN_ORIG_DIRECT" || name == "GN_ORIG_DIRECT_L" ||
         name == "GN_AGS";
}

std::string NloptOptions::validate() const {
  if (nlopt_algorithm_from_string(algorithm.c_str()) < 0)
    return "nlopt algorithm '" + algorithm + "': not an NLopt algorithm name (e.g. GN_ISRES, LN_COBYLA)";
  if (algorithm.size() > 1 && algorithm[1] == 'D')
    return "nlopt algorithm '" + algorithm + "': needs gradients, which a closed-loop simulation does not give";
  if (max_evaluations < 1) return "nlopt max_evaluations: must be >= 1";
  if (!(penalty > 0)) return "nlopt penalty: must be > 0";
  return {};
}

namespace {

struct Context {
  const Problem* p = nullptr;
  const NloptOptions* o = nullptr;
  const IterationCallback* cb = nullptr;
  bool native = false;
  long count = 0;
  std::vector<double> best_x;
  Evaluation best;
  bool have_best = false;
  std::vector<double> last_x;
  Evaluation last;
  // For the log
  double window_sum = 0;
  int window_n = 0, window_feasible = 0;
  std::vector<IterationRecord>* log = nullptr;
  std::chrono::steady_clock::time_point t0;

  const BatchEvaluator* eval = nullptr;
  nlopt::opt* opt = nullptr;

  const Evaluation& at(const std::vector<double>& x) {
    if (count > 0 && x == last_x) return last;  // constraints are asked for the same x
    if (count >= o->max_evaluations) {
      // The budget counts distinct closed-loop evaluations (NLopt's own
      // counter also counts repeated points): stop NLopt here.
      opt->force_stop();
      return last;
    }
    last = eval->evaluate(*p, {x}).front();
    last_x = x;
    ++count;
    if (!have_best || better(last, best)) {
      best = last;
      best_x = x;
      have_best = true;
    }
    window_sum += last.objective;
    ++window_n;
    window_feasible += last.feasible();
    if (window_n == o->log_every) flush();
    return last;
  }
  void flush() {
    if (window_n == 0) return;
    IterationRecord r;
    r.iteration = static_cast<int>(log->size()) + 1;
    r.evaluations = count;
    r.best = best.objective;
    r.best_violation = best.violation();
    r.mean = window_sum / window_n;
    r.feasible_fraction = static_cast<double>(window_feasible) / window_n;
    r.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log->push_back(r);
    if (*cb) (*cb)(r, static_cast<int>((o->max_evaluations + o->log_every - 1) / o->log_every));
    window_sum = 0;
    window_n = window_feasible = 0;
  }
};

double objective_fn(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(std::vector<double>(x, x + n));
  return c->native ? e.objective : e.objective + c->o->penalty * e.violation();
}

void constraints_fn(unsigned m, double* result, unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<Context*>(data);
  const Evaluation& e = c->at(std::vector<double>(x, x + n));
  for (unsigned i = 0; i < m; ++i) result[i] = e.constraints[i];
}

}  // namespace

OptimizationResult nlopt_optimize(const Problem& p, const NloptOptions& o, const IterationCallback& on_iteration,
                                  const BatchEvaluator& eval) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  if (o.time_budget_s > 0 && eval.distributed())
    throw ConfigError("--time-budget " + std::to_string(o.time_budget_s) + " with nlopt:" + o.algorithm +
                      ": not on several MPI ranks (NLopt's clock runs on each rank apart, so the ranks would stop at "
                      "different points); give a --budget of evaluations instead");
  const auto algo = nlopt_algorithm_from_string(o.algorithm.c_str());
  const std::size_t n = p.dimension();
  OptimizationResult r;
  r.algorithm = "nlopt:" + o.algorithm;
  Context ctx;
  ctx.p = &p;
  ctx.eval = &eval;
  ctx.o = &o;
  ctx.cb = &on_iteration;
  ctx.native = nlopt_supports_constraints(o.algorithm) && p.constraint_count() > 0;
  ctx.log = &r.log;
  ctx.t0 = std::chrono::steady_clock::now();

  nlopt::srand(o.seed);
  // Local derivative-free algorithms without constraint support run inside
  // NLopt's augmented Lagrangian (AUGLAG), which handles g(x) <= 0 for them;
  // the global ones minimise the penalised objective.
  const bool auglag = !ctx.native && p.constraint_count() > 0 && o.algorithm.rfind("LN_", 0) == 0;
  nlopt::opt opt(auglag ? nlopt::AUGLAG : static_cast<nlopt::algorithm>(algo), static_cast<unsigned>(n));
  ctx.opt = &opt;
  if (auglag) {
    nlopt::opt local(static_cast<nlopt::algorithm>(algo), static_cast<unsigned>(n));
    local.set_xtol_rel(1e-10);
    local.set_ftol_rel(1e-12);
    opt.set_local_optimizer(local);
    ctx.native = true;
  }
  const auto lo = p.lower_bounds(), hi = p.upper_bounds();
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective_fn, &ctx);
  if (ctx.native) {
    const std::vector<double> tol(p.constraint_count(), 0.0);
    opt.add_inequality_mconstraint(constraints_fn, &ctx, tol);
  }
  if (o.population > 0) opt.set_population(static_cast<unsigned>(o.population));
  // Local algorithms start from a seeded point with initial steps a tenth
  // of the box. When NLopt converges before the budget is spent, the run is
  // restarted from the best point with half the step, so that every
  // algorithm gets the same number of evaluations.
  Rng rng(derive_seed(o.seed, "nlopt-start"));
  std::vector<double> x(n), step(n);
  for (std::size_t d = 0; d < n; ++d) {
    x[d] = rng.uniform(lo[d], hi[d]);
    step[d] = 0.1 * (hi[d] - lo[d]);
  }
  int restarts = 0;
  for (;;) {
    const long left = o.max_evaluations - ctx.count;
    if (left <= 0) {
      r.stop_reason = StopReason::max_evaluations;
      break;
    }
    // NLopt's counter includes repeated points; ours (ctx.count) does not
    // and stops the run through force_stop. Its limit is only a safety net.
    opt.set_maxeval(static_cast<int>(std::min<long>(20 * left, 2000000000L)));
    if (o.time_budget_s > 0) {
      const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.t0).count();
      if (used >= o.time_budget_s) {
        r.stop_reason = StopReason::time_budget;
        break;
      }
      opt.set_maxtime(o.time_budget_s - used);
    }
    opt.set_initial_step(step);
    double f = 0.0;
    const long before = ctx.count;
    bool converged = false;
    try {
      const nlopt::result res = opt.optimize(x, f);
      if (res == nlopt::MAXEVAL_REACHED) {
        r.stop_reason = StopReason::max_evaluations;
        break;
      }
      if (res == nlopt::MAXTIME_REACHED) {
        r.stop_reason = StopReason::time_budget;
        break;
      }
      converged = true;
    } catch (const nlopt::forced_stop&) {
      r.stop_reason = StopReason::max_evaluations;
      break;
    } catch (const nlopt::roundoff_limited&) {
      converged = true;
    } catch (const std::invalid_argument& e) {
      throw ConfigError("nlopt " + o.algorithm + ": " + e.what());
    } catch (const std::runtime_error& e) {
      r.stop_reason = StopReason::failure;
      r.stop_detail = e.what();
      break;
    }
    if (converged && ctx.count == before) {  // nothing more to learn
      r.stop_reason = StopReason::converged;
      break;
    }
    ++restarts;
    x = ctx.best_x;
    for (auto& st : step) st *= 0.5;
  }
  r.restarts = restarts;
  ctx.flush();
  r.x = ctx.best_x;
  r.best = ctx.best;
  r.evaluations = ctx.count;
  r.iterations = static_cast<int>(r.log.size());
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.t0).count();
  return r;
}

}  // namespace raisc
