#include "optimize/tuning/tune_controller.hpp"

#include "core/config/work_limits.hpp"
#include "core/parallel/bytes.hpp"
#include "core/scenario/metric_columns.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/optimizer_registry.hpp"

#include "core/config/config_error.hpp"

namespace raisc {

std::string TuneOptions::validate() const {
  const OptimizerKind* kind = find_optimizer_kind(optimizer);
  if (!kind) return "--optimizer " + optimizer + ": must be " + optimizer_choices() + " (e.g. nlopt:GN_ISRES)";
  if (auto e = kind->validate(optimizer); !e.empty()) return "--optimizer " + optimizer + ": " + e;
  if (auto e = pso.validate(); !e.empty()) return e;
  if (budget < 0) return "--budget = " + std::to_string(budget) + ": must be >= 0";
  if (realisations < 1) return "--realisations = " + std::to_string(realisations) + ": must be >= 1";
  if (held_out < 0) return "--held-out = " + std::to_string(held_out) + ": must be >= 0";
  if (auto e = work_limit_message("--realisations", realisations, kMaxRealisations); !e.empty()) return e;
  if (auto e = work_limit_message("--held-out", held_out, kMaxRealisations); !e.empty()) return e;
  if (auto e = threads_rule(threads); !e.empty()) return e;
  try {
    (void)ConstraintAggregate::parse(aggregate);
  } catch (const ConfigError& e) {
    return std::string("--aggregate (aggregate): ") + e.what();
  }
  const double evaluations = budget > 0 ? static_cast<double>(budget) : static_cast<double>(pso.swarm) * pso.iterations;
  if (auto e = work_limit_message("closed-loop runs of the tuning (evaluations x --realisations)",
                                  evaluations * (realisations + 0.0), kMaxTuneRuns, 0, 0.01);
      !e.empty())
    return e;
  if (!(sprung_mass_scatter >= 0.0 && sprung_mass_scatter <= 0.5))
    return "--sprung-mass-scatter = " + std::to_string(sprung_mass_scatter) + ": must lie in [0, 0.5]";
  if (auto e = tuning_objective_rule("--objective", objective); !e.empty()) return e;
  return {};
}

OptimizationResult run_optimizer(const Problem& p, const TuneOptions& o, const IterationCallback& cb) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  return find_optimizer_kind(o.optimizer)->run(p, o, cb);
}

std::vector<SimResult> passive_runs(const ScenarioConfig& base, const std::vector<std::uint64_t>& seeds, double scatter,
                                    const BatchEvaluator& eval) {
  ScenarioConfig passive = base;
  passive.controller.type = "passive";
  passive.preview = PreviewParams{};  // the passive car looks at nothing (its road is the same realisation)
  const auto bytes = eval.map(seeds.size(), [&](std::size_t k) {
    const SimResult r = run_realisation(passive, seeds[k], scatter).result;
    ByteWriter w;
    put_run_outcome(w, r);
    return w.take();
  });
  std::vector<SimResult> out;
  for (const auto& b : bytes) {
    ByteReader r(b);
    out.push_back(get_run_outcome(r));
  }
  return out;
}

TunedSet tune_controller(const ScenarioConfig& base, const TuneOptions& o, const IterationCallback& cb) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  TunedSet t;
  for (int k = 0; k < o.realisations; ++k) t.tuning_seeds.push_back(tuning_realisation_seed(o.seed, k));
  for (int k = 0; k < o.held_out; ++k) t.held_out_seeds.push_back(held_out_realisation_seed(o.seed, k));
  TuningScenario s{base, t.tuning_seeds, o.objective, ConstraintAggregate::parse(o.aggregate), o.sprung_mass_scatter,
                   lanes_evaluator(o.evaluator)};
  const TuningProblem problem(s);
  t.keys = problem.variable_names();
  t.result = run_optimizer(problem, o, cb);
  t.gains = t.result.x;
  // The final scores, realisations in parallel (threads and ranks).
  const BatchEvaluator eval(o.threads, o.ranks, o.load, o.batcher);
  t.tuning = problem.score_of(eval.pieces(problem, t.gains));
  if (!t.held_out_seeds.empty()) {
    const TuningProblem held_out(
        TuningScenario{base, t.held_out_seeds, o.objective, {}, o.sprung_mass_scatter, lanes_evaluator(o.evaluator)});
    t.held_out = held_out.score_of(eval.pieces(held_out, t.gains));
    for (const SimResult& r : passive_runs(base, t.held_out_seeds, o.sprung_mass_scatter, eval))
      t.passive_held_out.push_back(r.metrics.rms_body_acc);
  }
  return t;
}

}  // namespace raisc
