#include "studies/workflow/tune_workflow.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/road/iso8608.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "core/stats/sample_summary.hpp"
#include "studies/workflow/paper_reference.hpp"
#include "core/config/value_rules.hpp"
#include "core/io/csv_row.hpp"

namespace raisc {

void TuneWorkflowOptions::describe(FieldRegistry& r) {
  r.list("roads", roads, "ISO 8608 road classes (A..H) to tune for, one gain set each");
  r.flag_name("--road");
  r.text("optimizer", tune.optimizer, "pso, or nlopt:NAME (e.g. nlopt:GN_ISRES, nlopt:LN_COBYLA)");
  r.integer("swarm", tune.pso.swarm, "-", "PSO particles");
  r.integer("iterations", tune.pso.iterations, "-", "PSO iterations incl. the initial swarm");
  r.count("budget", tune.budget, "-", "NLopt evaluations (0: swarm x iterations)");
  r.integer("stall", tune.pso.stall_iterations, "-",
            "PSO: stop after this many iterations without improvement (0: never, the paper's full budget; "
            "MATLAB particleswarm's default is 20)");
  r.number("stall_tolerance", tune.pso.stall_tolerance, "-", "PSO: relative improvement of the best that resets the stall count");
  r.number("inertia_start", tune.pso.inertia_start, "-", "PSO inertia w at the first iteration (linear to inertia_end)");
  r.number("inertia_end", tune.pso.inertia_end, "-", "PSO inertia w at the last iteration");
  r.number("cognitive", tune.pso.cognitive, "-", "PSO c1, pull towards each particle's best");
  r.flag_name("--c1");
  r.number("social", tune.pso.social, "-", "PSO c2, pull towards the swarm's best");
  r.flag_name("--c2");
  r.number("velocity_clamp", tune.pso.velocity_clamp, "-", "PSO largest velocity as a fraction of each gain's range");
  r.text("boundary", tune.pso.boundary, "PSO: what a particle leaving the ranges does", {"clamp", "reflect", "random"});
  r.number("time_budget", tune.pso.time_budget_s, "s", "stop after this wall time (0: none; makes the result depend on the machine)");
  r.integer("realisations", tune.realisations, "-", "road realisations in the objective (their mean)");
  r.integer("held_out", tune.held_out, "-", "held-out realisations: the check against passive and the violation statistics");
  r.text("aggregate", tune.aggregate,
         "each constraint over the realisations: worst (met on every road) or quantile:Q (met on ceil(Q N) of them)");
  r.number("sprung_mass_scatter", tune.sprung_mass_scatter, "-",
           "parameter scatter: each realisation's sprung mass x (1 + s u), u uniform in [-1, 1] from its seed, the "
           "controller designed on the nominal car (tuning and held-out roads; 0: none)");
  r.text("objective", tune.objective, "what is minimised (the mean over the realisations)", tuning_objectives());
  r.text("evaluator", tune.evaluator, kEvaluatorDoc, evaluator_names());
  r.seed("seed", tune.seed, "tuning seed: the optimiser and the road realisations derive from it "
                            "(a study stage: derived from the study seed and the stage name)");
  r.flag_name("--tune-seed");
}

std::string TuneWorkflowOptions::validate() const {
  if (auto e = iso8608_classes_rule(roads); !e.empty()) return "roads: " + e;
  return tune.validate();
}

namespace {

/// Roads of a score that fail or break a limit (a design that cannot run fails them all).
int roads_violated(const GainScore& g, std::size_t roads) {
  if (!g.evaluation.ok) return static_cast<int>(roads);
  return static_cast<int>(std::count_if(g.runs.begin(), g.runs.end(), [](const Metrics& m) { return !m.constraints_ok; }));
}

}  // namespace

TunedRoad tune_road(const ScenarioConfig& base, const std::string& road, const TuneOptions& o, const IterationCallback& cb) {
  ScenarioConfig cfg = base;
  cfg.road.type = "iso";
  cfg.road.road_class = road;
  const TunedSet t = tune_controller(cfg, o, cb);
  const std::string controller = cfg.controller.type;
  const auto ranges = cfg.controller.gain_ranges();
  TunedRoad out;
  out.road = road;
  out.feasible = t.result.best.feasible();
  // Held-out statistics: mean and CI of the RMS, worst case of each constraint.
  std::vector<double> ho;
  double ho_stroke = 0, ho_force = 0, ho_sc = 0;
  bool ho_ok = t.held_out.evaluation.ok;
  const int ho_roads = static_cast<int>(t.held_out_seeds.size());
  const int ho_violations = roads_violated(t.held_out, t.held_out_seeds.size());
  const double ho_fraction = ho_roads > 0 ? static_cast<double>(ho_violations) / ho_roads : 0.0;
  const double ho_bound = ho_roads > 0 ? violation_upper_bound(ho_violations, ho_roads) : 1.0;
  double ho_worst = 0;
  for (const auto& m : t.held_out.runs) {
    ho_worst = std::max(ho_worst, m.rms_body_acc);
    ho.push_back(m.rms_body_acc);
    ho_stroke = std::max(ho_stroke, m.max_abs_stroke);
    ho_force = std::max(ho_force, m.max_abs_force);
    ho_sc = std::max(ho_sc, m.max_tire_load_ratio);
    ho_ok = ho_ok && m.constraints_ok;
  }
  const auto hs = summarize(ho);
  const auto ps = summarize(t.passive_held_out);
  // Eq (43) on the held-out roads; undefined (empty) when none were held out.
  const double dec = ps.mean > 0 ? 100.0 * (1.0 - hs.mean / ps.mean) : std::numeric_limits<double>::quiet_NaN();
  double t_stroke = 0, t_force = 0, t_sc = 0;
  const int t_violations = roads_violated(t.tuning, t.tuning_seeds.size());
  for (const auto& m : t.tuning.runs) {
    t_stroke = std::max(t_stroke, m.max_abs_stroke);
    t_force = std::max(t_force, m.max_abs_force);
    t_sc = std::max(t_sc, m.max_tire_load_ratio);
  }
  CsvRow row(9);
  row << controller << road << o.optimizer << seed_text(o.seed) << t.tuning.evaluation.status << t.result.evaluations
      << t.result.iterations << t.result.stop_text() << t.tuning.evaluation.objective << t.tuning.evaluation.feasible()
      << t_stroke << t_force << t_sc << hs.mean << hs.ci95_half << ps.mean << dec << ho_stroke << ho_force << ho_sc
      << ho_ok << o.aggregate << t_violations << ho_roads;
  if (ho_roads > 0)
    row << ho_violations << ho_fraction << ho_bound << ho_worst;
  else
    row.blank().blank().blank().blank();
  for (double g : t.gains) row << g;
  out.table_row = row.str();
  for (const auto& r : t.result.log) {
    CsvRow l(9);
    l << road << r.iteration << r.evaluations << r.best << r.best_violation << r.mean << r.feasible_fraction << r.stall;
    out.log_rows.push_back(l.str());
  }
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    CsvRow g(6);
    g << controller << road << t.keys[i] << ranges[i].lo << ranges[i].hi << t.gains[i]
      << (controller == "hosm" ? paper_text({"table2", road, t.keys[i]}) : std::string());
    out.gains_rows.push_back(g.str());
  }
  YAML::Node set;
  for (std::size_t i = 0; i < t.keys.size(); ++i) set["gains"][t.keys[i]] = rules::shortest(t.gains[i]);
  YAML::Node m;
  m["objective"] = rules::shortest(t.tuning.evaluation.objective);
  const auto& g = t.tuning.evaluation.constraints;
  m["g_stroke"] = rules::shortest(g.empty() ? 0.0 : g[0]);
  m["g_force"] = rules::shortest(g.size() > 1 ? g[1] : 0.0);
  m["g_tire_load"] = rules::shortest(g.size() > 2 ? g[2] : 0.0);
  m["feasible"] = t.tuning.evaluation.feasible();
  m["status"] = t.tuning.evaluation.status;
  if (o.sprung_mass_scatter > 0) m["sprung_mass_scatter"] = rules::shortest(o.sprung_mass_scatter);
  if (hs.n > 0) {  // nothing held out: no held-out figures (never NaN)
    m["held_out_rms_body_acc"] = rules::shortest(hs.mean);
    m["held_out_passive_rms_body_acc"] = rules::shortest(ps.mean);
    m["held_out_decrease_pct"] = rules::shortest(dec);
    m["held_out_constraints_ok"] = ho_ok;
    m["held_out_rms_body_acc_ci95"] = rules::shortest(hs.ci95_half);
    m["held_out_rms_body_acc_worst"] = rules::shortest(ho_worst);
    m["held_out_roads"] = ho_roads;
    m["held_out_violations"] = ho_violations;
    m["held_out_violation_fraction"] = rules::shortest(ho_fraction);
    m["held_out_violation_upper95"] = rules::shortest(ho_bound);
  }
  m["aggregate"] = o.aggregate;
  m["tuning_roads"] = static_cast<int>(t.tuning_seeds.size());
  m["tuning_violations"] = t_violations;
  set["metrics"] = m;
  YAML::Node p;
  p["stop_reason"] = t.result.stop_text();
  p["evaluations"] = t.result.evaluations;
  for (auto s : t.tuning_seeds) p["tuning_seeds"].push_back(s);
  for (auto s : t.held_out_seeds) p["held_out_seeds"].push_back(s);
  set["provenance"] = p;
  out.set = set;
  char held[128] = "no held-out roads";
  if (hs.n > 0) std::snprintf(held, sizeof held, "held-out %.5g vs passive %.5g (%.1f %%)", hs.mean, ps.mean, dec);
  char line[512];
  std::snprintf(line, sizeof line, "%s %s: objective %.5g m/s^2 (%s), %s, %ld evaluations, %.1f s, stop: %s",
                controller.c_str(), road.c_str(), t.tuning.evaluation.objective, out.feasible ? "feasible" : "INFEASIBLE",
                held, t.result.evaluations, t.result.wall_time_s, t.result.stop_text().c_str());
  out.summary = line;
  if (ho_roads > 0) {
    // The statement the held-out roads support (Clopper-Pearson, 95 %).
    std::snprintf(line, sizeof line,
                  "; constraints broken on %d of %d tuning roads (%s) and %d of %d held-out roads: violation "
                  "probability <= %.3g with 95 %% confidence",
                  t_violations, static_cast<int>(t.tuning_seeds.size()), o.aggregate.c_str(), ho_violations, ho_roads,
                  ho_bound);
    out.summary += line;
  }
  return out;
}

std::vector<TunedRoad> tune_roads(const ScenarioConfig& base, const std::vector<std::string>& roads, const TuneOptions& o,
                                  const std::function<void(std::size_t, const IterationRecord&, int)>& cb,
                                  const std::function<void(std::size_t, const TunedRoad&)>& done) {
  std::mutex m;  // the iteration callbacks, one at a time
  return side_by_side<TunedRoad>(
      roads.size(), o.ranks, o.batcher, o.threads, o.load,
      [&](std::size_t k, TaskBatcher* batcher) {
        TuneOptions own = o;
        own.batcher = batcher;
        IterationCallback road_cb;
        if (cb)
          road_cb = [&, k](const IterationRecord& r, int max_it) {
            std::lock_guard<std::mutex> lock(m);
            cb(k, r, max_it);
          };
        return tune_road(base, roads[k], own, road_cb);
      },
      done);
}

std::string TunedRoad::payload() const {
  YAML::Node n;
  n["road"] = road;
  n["feasible"] = feasible;
  n["table"] = table_row;
  for (const auto& l : log_rows) n["log"].push_back(l);
  for (const auto& g : gains_rows) n["gains"].push_back(g);
  n["set"] = set;
  YAML::Emitter em;
  em.SetDoublePrecision(17);
  em << YAML::Flow << n;
  std::string s = em.c_str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

namespace {

/// A node read from a flow line, written back as a fresh one would be
/// (yaml-cpp keeps the style a node was read in).
void block_style(YAML::Node n) {
  if (!n.IsMap() && !n.IsSequence()) return;
  n.SetStyle(YAML::EmitterStyle::Block);
  if (n.IsMap())
    for (auto kv : n) block_style(kv.second);
  else
    for (auto x : n) block_style(x);
}

}  // namespace

TunedRoad TunedRoad::from_payload(const std::string& line) {
  const YAML::Node n = YAML::Load(line);
  TunedRoad t;
  t.road = n["road"].as<std::string>();
  t.feasible = n["feasible"].as<bool>();
  t.table_row = n["table"].as<std::string>();
  if (n["log"]) t.log_rows = n["log"].as<std::vector<std::string>>();
  if (n["gains"]) t.gains_rows = n["gains"].as<std::vector<std::string>>();
  t.set = n["set"];
  block_style(t.set);
  t.summary = t.road + ": resumed";
  return t;
}

std::string tune_table_header(const std::vector<GainRange>& ranges) {
  std::string h =
      "controller,road,optimizer,tune_seed,status,evaluations,iterations,stop_reason,objective,feasible,"
      "tuning_max_abs_stroke_m,tuning_max_abs_force_N,tuning_max_tire_load_ratio,held_out_rms_body_acc_m_s2,"
      "held_out_rms_body_acc_ci95,held_out_passive_rms_body_acc_m_s2,held_out_decrease_pct,held_out_max_abs_stroke_m,"
      "held_out_max_abs_force_N,held_out_max_tire_load_ratio,held_out_constraints_ok,aggregate,tuning_violations,"
      "held_out_roads,held_out_violations,held_out_violation_fraction,held_out_violation_upper95,"
      "held_out_rms_body_acc_worst_m_s2";
  for (const auto& r : ranges) h += "," + r.key;
  return h;
}

void add_tune_files(AtomicFileSet& files, const TuneFiles& paths, ControllerDatabase db,
                    const std::vector<TunedRoad>& roads, const std::vector<GainRange>& ranges) {
  std::ostringstream table, log, gains;
  table << tune_table_header(ranges) << '\n';
  log << "road,iteration,evaluations,best_objective,best_violation,mean_objective,feasible_fraction,stall\n";
  gains << "controller,road,parameter,range_lo,range_hi,ours,paper\n";
  db.sets.clear();
  for (const auto& r : roads) {
    table << r.table_row << '\n';
    for (const auto& l : r.log_rows) log << l << '\n';
    for (const auto& g : r.gains_rows) gains << g << '\n';
    GainSet s;
    s.name = r.road;
    for (const auto& kv : r.set["gains"]) s.gains.emplace_back(kv.first.as<std::string>(), kv.second.as<double>());
    s.metrics = r.set["metrics"];
    s.provenance = r.set["provenance"];
    db.sets.push_back(s);
  }
  if (!paths.database.empty()) files.add(paths.database, controller_database_text(db));
  if (!paths.table.empty()) files.add(paths.table, table.str());
  if (!paths.log.empty()) files.add(paths.log, log.str());
  if (!paths.gains.empty()) files.add(paths.gains, gains.str());
}

}  // namespace raisc

namespace raisc {

namespace {

/// One gain set on several roads: each road's TuningProblem, their pieces
/// one after the other.
class RoadsProblem final : public Problem {
 public:
  explicit RoadsProblem(std::vector<std::unique_ptr<TuningProblem>> roads) : roads_(std::move(roads)) {
    for (const auto& r : roads_) first_.push_back(total_), total_ += r->pieces();
  }
  std::size_t dimension() const override { return roads_.front()->dimension(); }
  std::vector<double> lower_bounds() const override { return roads_.front()->lower_bounds(); }
  std::vector<double> upper_bounds() const override { return roads_.front()->upper_bounds(); }
  std::size_t constraint_count() const override { return roads_.front()->constraint_count(); }
  std::vector<std::string> variable_names() const override { return roads_.front()->variable_names(); }
  Evaluation evaluate(const std::vector<double>& x) const override {
    std::vector<std::string> pieces;
    for (std::size_t k = 0; k < total_; ++k) pieces.push_back(evaluate_piece(x, k));
    return combine(x, pieces);
  }
  std::size_t pieces() const override { return total_; }
  std::string evaluate_piece(const std::vector<double>& x, std::size_t k) const override {
    const std::size_t r = road_of(k);
    return roads_[r]->evaluate_piece(x, k - first_[r]);
  }
  std::size_t piece_group() const override { return roads_.front()->piece_group(); }
  std::vector<std::string> evaluate_pieces(const std::vector<PieceRef>& refs) const override {
    // Each road's pieces together (its realisations share their roads).
    std::vector<std::string> out(refs.size());
    for (std::size_t r = 0; r < roads_.size(); ++r) {
      std::vector<PieceRef> mine;
      std::vector<std::size_t> where;
      for (std::size_t i = 0; i < refs.size(); ++i)
        if (road_of(refs[i].k) == r) mine.push_back({refs[i].x, refs[i].k - first_[r]}), where.push_back(i);
      if (mine.empty()) continue;
      auto got = roads_[r]->evaluate_pieces(mine);
      for (std::size_t j = 0; j < where.size(); ++j) out[where[j]] = std::move(got[j]);
    }
    return out;
  }
  Evaluation combine(const std::vector<double>& x, const std::vector<std::string>& pieces) const override {
    Evaluation e;
    e.objective = 0.0;
    e.constraints.assign(constraint_count(), -std::numeric_limits<double>::infinity());
    for (std::size_t r = 0; r < roads_.size(); ++r) {
      const std::vector<std::string> mine(pieces.begin() + static_cast<long>(first_[r]),
                                          pieces.begin() + static_cast<long>(first_[r] + roads_[r]->pieces()));
      const Evaluation er = roads_[r]->combine(x, mine);
      e.objective += er.objective / static_cast<double>(roads_.size());
      for (std::size_t i = 0; i < e.constraints.size(); ++i) e.constraints[i] = std::max(e.constraints[i], er.constraints[i]);
      if (!er.ok && e.ok) e.ok = false, e.status = er.status;
    }
    return e;
  }

 private:
  std::size_t road_of(std::size_t k) const {
    std::size_t r = 0;
    while (r + 1 < first_.size() && first_[r + 1] <= k) ++r;
    return r;
  }
  std::vector<std::unique_ptr<TuningProblem>> roads_;
  std::vector<std::size_t> first_;
  std::size_t total_ = 0;
};

}  // namespace

std::unique_ptr<Problem> roads_tuning_problem(const ScenarioConfig& base, const std::vector<std::string>& roads,
                                              const TuneOptions& o) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  if (roads.empty()) throw ConfigError("roads: give at least one ISO 8608 road class");
  std::vector<std::unique_ptr<TuningProblem>> problems;
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.realisations; ++k) seeds.push_back(tuning_realisation_seed(o.seed, k));
  if (auto e = iso8608_classes_rule(roads); !e.empty()) throw ConfigError("roads: " + e);
  for (const auto& road : roads) {
    ScenarioConfig cfg = base;
    cfg.road.type = "iso";
    cfg.road.road_class = road;
    problems.push_back(std::make_unique<TuningProblem>(TuningScenario{
        cfg, seeds, o.objective, ConstraintAggregate::parse(o.aggregate), o.sprung_mass_scatter, lanes_evaluator(o.evaluator)}));
  }
  if (problems.size() == 1) return std::move(problems.front());
  return std::make_unique<RoadsProblem>(std::move(problems));
}

std::vector<Evaluation> evaluate_points(const Problem& p, const std::vector<std::vector<double>>& xs, int threads) {
  return BatchEvaluator(threads).evaluate(p, xs);
}

}  // namespace raisc
