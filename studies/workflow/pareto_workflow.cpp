#include "studies/workflow/pareto_workflow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/csv_row.hpp"
#include "core/random/rng.hpp"
#include "core/road/iso8608.hpp"
#include "optimize/tuning/tune_controller.hpp"
#include "optimize/algorithm/pareto_front.hpp"
#include "optimize/pareto/design_front.hpp"
#include "optimize/pareto/h2_reference.hpp"

namespace raisc {

void ParetoWorkflowOptions::describe(FieldRegistry& r) {
  r.list("roads", roads, "ISO 8608 road classes (A..H), one front each");
  r.flag_name("--road");
  std::vector<std::string> names;
  for (const auto& o : design_objectives()) names.push_back(o.name);
  r.list("objectives", objectives, "what is minimised together (>= 2; docs/tuning.md 'Pareto fronts')", names);
  r.text("model", model,
         "simulation: the design's closed loop on the roads; h2: the reference front, LQR with an ideal force actuator "
         "in closed form (3-sigma limits)",
         {"simulation", "h2"});
  r.integer("population", nsga2.population, "-", "NSGA-II population (a multiple of 4, >= 8)");
  r.integer("generations", nsga2.generations, "-", "NSGA-II generations after the initial population");
  r.number("crossover", nsga2.crossover, "-", "NSGA-II SBX crossover probability");
  r.number("eta_crossover", nsga2.eta_crossover, "-", "NSGA-II SBX distribution index");
  r.number("mutation", nsga2.mutation, "-", "NSGA-II polynomial mutation probability per gain (0: 1 / number of gains)");
  r.number("eta_mutation", nsga2.eta_mutation, "-", "NSGA-II polynomial mutation distribution index");
  r.integer("realisations", realisations, "-", "road realisations per evaluation (peak objectives and constraints aggregated)");
  r.text("aggregate", aggregate, "peak objectives and constraints over the realisations: worst or quantile:Q");
  r.number("sprung_mass_scatter", sprung_mass_scatter, "-",
           "parameter scatter: each realisation's sprung mass x (1 + s u), u uniform in [-1, 1] from its seed, the "
           "controller designed on the nominal car (0: none)");
  r.text("evaluator", evaluator, kEvaluatorDoc, evaluator_names());
  r.number("preview", preview, "s",
           "road preview horizon: h2, the exact preview LQ's front (docs/preview.md); simulation, the runs' "
           "preview.horizon_s (a design that uses preview); 0: none");
  r.number("reference_scale", reference_scale, "-", "hypervolume reference point = this x the passive car's point");
  r.seed("seed", seed, "front seed: NSGA-II and the road realisations derive from it (the same seed, the same roads "
                       "for every design; a study stage: derived from the study seed and the stage name unless given)");
  r.flag_name("--pareto-seed");
}

std::string ParetoWorkflowOptions::validate() const {
  if (auto e = iso8608_classes_rule(roads); !e.empty()) return "roads: " + e;
  if (auto e = objectives_rule(objectives); !e.empty()) return "objectives: " + e;
  if (model != "simulation" && model != "h2") return "model = " + shown_value(model) + ": must be simulation or h2";
  if (model == "h2")
    if (auto e = h2_objectives_rule(objectives); !e.empty()) return "objectives: " + e;
  if (auto e = nsga2.validate(); !e.empty()) return e;
  if (realisations < 1) return "realisations = " + std::to_string(realisations) + ": must be >= 1";
  if (auto e = work_limit_message("realisations", realisations, kMaxRealisations); !e.empty()) return e;
  if (auto e = work_limit_message("pareto runs per road (population x (generations + 1) x realisations)",
                                  runs_per_road(), kMaxTuneRuns);
      !e.empty())
    return e;
  try {
    (void)ConstraintAggregate::parse(aggregate);
  } catch (const ConfigError& e) {
    return e.what();
  }
  if (!(sprung_mass_scatter >= 0.0 && sprung_mass_scatter <= 0.5))
    return "sprung_mass_scatter = " + rules::shortest(sprung_mass_scatter) + ": must lie in [0, 0.5]";
  if (model == "h2" && sprung_mass_scatter > 0) return "sprung_mass_scatter: the h2 reference front is of the nominal car";
  if (!(std::isfinite(preview) && preview >= 0.0 && preview <= 5.0))
    return "preview = " + rules::shortest(preview) + ": must lie in [0, 5] s";
  if (!(reference_scale > 1.0 && reference_scale <= 100.0))
    return "reference_scale = " + rules::shortest(reference_scale) + ": must lie in (1, 100]";
  return threads_rule(threads);
}

double ParetoWorkflowOptions::runs_per_road() const {
  if (model == "h2") return 0.0;
  return static_cast<double>(nsga2.population) * (nsga2.generations + 1.0) * realisations;
}

namespace {

std::string header_of(const std::string& first, const std::vector<std::string>& objectives,
                      const std::vector<int>& kept, const std::vector<std::string>& variables) {
  std::string h = first;
  for (const auto& o : objectives) h += "," + o;
  for (int j : kept) h += std::string(",g_") + limit_name(j);
  for (const auto& v : variables) h += "," + v;
  return h;
}

}  // namespace

std::string pareto_summary_header(const std::vector<std::string>& objectives) {
  std::string h = "controller,road,model,pareto_seed,population,generations,realisations,aggregate,evaluations,"
                  "feasible_evaluations,status,points";
  for (const auto& o : objectives) h += ",passive_" + o;
  for (const auto& o : objectives) h += ",reference_" + o;
  h += ",hypervolume,best_" + objectives.at(0) + "_no_worse_than_passive,decrease_no_worse_than_passive_pct";
  return h;
}

FrontRoad pareto_road(const ScenarioConfig& base, const std::string& road, const ParetoWorkflowOptions& o,
                      const GenerationCallback& cb) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  ScenarioConfig cfg = base;
  cfg.road.type = "iso";
  cfg.road.road_class = road;
  // A preview front's rows say their horizon in the design's name.
  const std::string previewed = o.preview > 0.0 ? "_preview_" + rules::shortest(o.preview) + "s" : "";
  if (o.preview > 0.0) {
    cfg.preview.horizon_s = o.preview;
    cfg.preview.horizon_m = 0.0;
  }
  const ConstraintAggregate agg = ConstraintAggregate::parse(o.aggregate);
  const BatchEvaluator eval(o.threads, o.ranks, o.load, o.batcher);
  std::unique_ptr<Problem> problem;
  std::vector<double> passive;  // empty when the passive car could not run
  std::string design;
  if (o.model == "h2") {
    auto h = std::make_unique<H2ReferenceProblem>(cfg, o.objectives);
    passive = h->passive_point();
    design = "lqr_h2_ideal" + previewed;
    problem = std::move(h);
  } else {
    if (cfg.controller.gain_ranges().empty())
      throw ConfigError("controller.type = " + cfg.controller.type + ": has no tuned gains, so no front");
    std::vector<std::uint64_t> seeds;
    for (int k = 0; k < o.realisations; ++k) seeds.push_back(tuning_realisation_seed(o.seed, k));
    problem = std::make_unique<DesignFrontProblem>(TuningScenario{cfg, seeds, "rms_body_acc", agg, o.sprung_mass_scatter, lanes_evaluator(o.evaluator)}, o.objectives);
    if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);  // e.g. a design that cannot use preview
    design = cfg.controller.type + previewed;
    std::vector<Metrics> pm;
    bool ok = true;
    for (const SimResult& r : passive_runs(cfg, seeds, o.sprung_mass_scatter, eval)) {
      ok = ok && r.status == SimStatus::ok;
      pm.push_back(r.metrics);
    }
    if (ok) passive = objective_values(pm, o.objectives, agg);
  }
  const std::vector<int> kept = kept_limits(o.objectives);
  FrontRoad out;
  out.road = road;
  out.header = header_of("controller,road,point", o.objectives, kept, problem->variable_names());
  Nsga2Options n = o.nsga2;
  n.seed = derive_seed(o.seed, "pareto-nsga2");
  const ParetoResult r = nsga2_optimize(*problem, n, eval, [&](int g, long evals, std::size_t points) {
    CsvRow l(9);
    l << road << g << evals << points;
    out.log_rows.push_back(l.str());
    if (cb) cb(g, evals, points);
  });
  out.found = !r.front.empty();
  std::vector<std::vector<double>> pts;
  for (std::size_t i = 0; i < r.front.size(); ++i) {
    const FrontPoint& p = r.front[i];
    pts.push_back(p.evaluation.objectives);
    CsvRow row(9);
    row << design << road << i;
    for (double f : p.evaluation.objectives) row << f;
    for (double g : p.evaluation.constraints) row << g;
    for (double x : p.x) row << x;
    out.front_rows.push_back(row.str());
  }
  // The hypervolume inside reference_scale x the passive point, and the
  // best first objective among the points no worse than passive elsewhere.
  std::vector<double> ref;
  for (double v : passive) ref.push_back(o.reference_scale * v);
  const double hv = ref.empty() ? std::numeric_limits<double>::quiet_NaN() : hypervolume(pts, ref);
  double best = std::numeric_limits<double>::quiet_NaN();
  if (!passive.empty())
    for (const auto& p : pts) {
      bool no_worse = true;
      for (std::size_t j = 1; j < p.size(); ++j) no_worse = no_worse && p[j] <= passive[j];
      if (no_worse && !(p[0] >= best)) best = p[0];
    }
  const double dec = std::isfinite(best) ? 100.0 * (1.0 - best / passive[0]) : std::numeric_limits<double>::quiet_NaN();
  CsvRow s(9);
  s << design << road << o.model << seed_text(o.seed) << o.nsga2.population << o.nsga2.generations
    << (o.model == "h2" ? 0 : o.realisations) << o.aggregate << r.evaluations << r.feasible
    << (r.front.empty() ? "no_feasible_point" : "ok") << r.front.size();
  for (std::size_t j = 0; j < o.objectives.size(); ++j)
    if (passive.empty()) s.blank(); else s << passive[j];
  for (std::size_t j = 0; j < o.objectives.size(); ++j)
    if (ref.empty()) s.blank(); else s << ref[j];
  s << hv << best << dec;
  out.summary_row = s.str();
  char line[320];
  std::snprintf(line, sizeof line, "%s %s: %zu points, hypervolume %.4g, %ld evaluations, %.1f s; ", design.c_str(),
                road.c_str(), r.front.size(), hv, r.evaluations, r.wall_time_s);
  out.summary = line;
  if (std::isfinite(best)) {
    std::snprintf(line, sizeof line, "best %s no worse than passive elsewhere %.4g (%.1f %% below passive)",
                  o.objectives[0].c_str(), best, dec);
    out.summary += line;
  } else {
    out.summary += "no point is as good as passive in " + std::string(o.objectives.size() > 2 ? "the other objectives" : o.objectives[1]);
  }
  return out;
}

std::vector<FrontRoad> pareto_roads(const ScenarioConfig& base, const std::vector<std::string>& roads,
                                    const ParetoWorkflowOptions& o,
                                    const std::function<void(std::size_t, const FrontRoad&)>& done) {
  return side_by_side<FrontRoad>(
      roads.size(), o.ranks, o.batcher, o.threads, o.load,
      [&](std::size_t k, TaskBatcher* batcher) {
        ParetoWorkflowOptions own = o;
        own.batcher = batcher;
        return pareto_road(base, roads[k], own);
      },
      done);
}

std::string FrontRoad::payload() const {
  YAML::Node n;
  n["road"] = road;
  n["found"] = found;
  n["header"] = header;
  for (const auto& l : front_rows) n["front"].push_back(l);
  for (const auto& l : log_rows) n["log"].push_back(l);
  n["summary"] = summary_row;
  YAML::Emitter em;
  em << YAML::Flow << n;
  std::string s = em.c_str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

FrontRoad FrontRoad::from_payload(const std::string& line) {
  const YAML::Node n = YAML::Load(line);
  FrontRoad f;
  f.road = n["road"].as<std::string>();
  f.found = n["found"].as<bool>();
  f.header = n["header"].as<std::string>();
  if (n["front"]) f.front_rows = n["front"].as<std::vector<std::string>>();
  if (n["log"]) f.log_rows = n["log"].as<std::vector<std::string>>();
  f.summary_row = n["summary"].as<std::string>();
  f.summary = f.road + ": resumed";
  return f;
}

void add_pareto_files(AtomicFileSet& files, const ParetoFiles& paths, const ParetoWorkflowOptions& o,
                      const std::vector<FrontRoad>& roads) {
  std::ostringstream front, summary, log;
  front << (roads.empty() ? std::string("controller,road,point") : roads.front().header) << '\n';
  summary << pareto_summary_header(o.objectives) << '\n';
  log << "road,generation,evaluations,front_points\n";
  for (const auto& r : roads) {
    for (const auto& l : r.front_rows) front << l << '\n';
    summary << r.summary_row << '\n';
    for (const auto& l : r.log_rows) log << l << '\n';
  }
  if (!paths.front.empty()) files.add(paths.front, front.str());
  if (!paths.summary.empty()) files.add(paths.summary, summary.str());
  if (!paths.log.empty()) files.add(paths.log, log.str());
}

}  // namespace raisc
