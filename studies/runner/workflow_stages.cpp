// The stage kinds that run a workflow (studies/workflow/): tune,
// fit-actuator, train-classifier, paper-tables. Each is an adapter: the
// stage's typed options, where its files go, its sidecar.
#include "studies/runner/stage_context.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/run_environment.hpp"
#include "studies/runner/stage_journal.hpp"
#include "studies/workflow/classifier_workflow.hpp"
#include "studies/workflow/fit_workflow.hpp"
#include "studies/workflow/report_workflow.hpp"
#include "studies/workflow/paper_tables.hpp"
#include "studies/workflow/pareto_workflow.hpp"
#include "studies/workflow/tune_workflow.hpp"

namespace raisc {

namespace {

/// A per-road stage's roads: those the journal holds as they were
/// (T::from_payload, counted as resumed), the others by run_roads(roads
/// left, done) side by side, each journaled and reported as it ends.
template <class T, class RunRoads>
std::vector<T> resume_or_run(StageContext& cx, const StudyStage& st, const std::vector<std::string>& roads,
                             const std::map<std::size_t, std::string>& rows, std::optional<StageJournal>& journal,
                             StageOutcome& out, RunRoads&& run_roads) {
  std::vector<T> all(roads.size());
  std::vector<std::size_t> todo;
  std::vector<std::string> todo_roads;
  for (std::size_t ri = 0; ri < roads.size(); ++ri)
    if (const auto it = rows.find(ri); it != rows.end()) {
      all[ri] = T::from_payload(it->second);
      ++out.resumed;
    } else {
      todo.push_back(ri);
      todo_roads.push_back(roads[ri]);
    }
  std::size_t finished = out.resumed;
  if (cx.opt.progress && finished > 0) cx.opt.progress(st.name, finished, roads.size());
  const std::vector<T> fresh = run_roads(todo_roads, [&](std::size_t k, const T& r) {
    if (journal) journal->append(todo[k], r.payload());
    if (cx.opt.progress) cx.opt.progress(st.name, ++finished, roads.size());
  });
  for (std::size_t k = 0; k < todo.size(); ++k) all[todo[k]] = fresh[k];
  return all;
}

}  // namespace

StageOutcome run_pareto(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string start = utc_now();
  ParetoWorkflowOptions o = st.pareto;  // read and checked when the study was loaded
  o.threads = cx.opt.threads;
  o.ranks = &cx.ranks;  // every rank runs the same NSGA-II, each generation's runs spread over them
  o.load = &cx.load;
  if (auto e = o.validate(); !e.empty()) throw ConfigError(cx.spec.file + ": stage " + st.name + ": " + e);
  std::optional<StageJournal> journal;  // the root's; one row per road class
  const std::map<std::size_t, std::string> rows = open_stage_journal(cx, st, hash, o.roads.size(), journal);
  const ScenarioConfig base = stage_config(cx, st);
  out.cases = o.roads.size();
  if (cx.opt.progress) cx.opt.progress(st.name, 0, o.roads.size());
  const auto fronts = resume_or_run<FrontRoad>(cx, st, o.roads, rows, journal, out, [&](const auto& left, const auto& done) {
    return pareto_roads(base, left, o, done);
  });
  for (const auto& f : fronts)
    if (!f.found) ++out.failed;
  if (!cx.ranks.root()) return out;  // the root writes the stage's files
  const std::string stem = cx.dir + "/" + st.name;
  const ParetoFiles paths{stem + ".csv", stem + "_summary.csv", stem + "_log.csv"};
  AtomicFileSet files;
  add_pareto_files(files, paths, o, fronts);
  files.commit();
  out.files = {paths.front, paths.summary, paths.log};
  write_sidecar(cx, st, paths.front, hash, start, o.roads.size(), out.failed, base, out.files);
  journal->remove();
  return out;
}

StageOutcome run_tune(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string start = utc_now();
  TuneOptions t = st.tune.tune;  // read and checked when the study was loaded
  const std::vector<std::string>& roads = st.tune.roads;
  t.threads = cx.opt.threads;
  t.ranks = &cx.ranks;  // every rank tunes together, each generation's runs spread over them
  t.load = &cx.load;
  if (auto e = t.validate(); !e.empty()) throw ConfigError(cx.spec.file + ": stage " + st.name + ": " + e);
  // One journal row per tuned road class: its rows of every file.
  std::optional<StageJournal> journal;  // the root's
  const std::map<std::size_t, std::string> rows = open_stage_journal(cx, st, hash, roads.size(), journal);
  const ScenarioConfig base = stage_config(cx, st);
  out.cases = roads.size();
  if (cx.opt.progress) cx.opt.progress(st.name, 0, roads.size());
  const auto tuned = resume_or_run<TunedRoad>(cx, st, roads, rows, journal, out, [&](const auto& left, const auto& done) {
    return tune_roads(base, left, t, {}, done);
  });
  for (const auto& r : tuned)
    if (!r.feasible) ++out.failed;
  if (!cx.ranks.root()) return out;  // the root writes the stage's files
  ControllerDatabase db;
  db.controller = base.controller.type;
  db.description = "tuned by study " + cx.spec.name + ", stage " + st.name;
  YAML::Node prov;
  prov["stage_hash"] = hash;
  prov["tune_seed"] = t.seed;
  prov["optimizer"] = t.optimizer;
  db.provenance = prov;
  const std::string stem = cx.dir + "/" + st.name;
  const TuneFiles paths{stem + ".csv", stem + ".yaml", stem + "_log.csv", stem + "_gains.csv"};
  AtomicFileSet files;
  add_tune_files(files, paths, db, tuned, base.controller.gain_ranges());
  files.commit();
  out.files = {paths.table, paths.database, paths.log, paths.gains};
  write_sidecar(cx, st, paths.table, hash, start, roads.size(), out.failed, base, out.files);
  journal->remove();
  return out;
}

StageOutcome run_fit(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  if (!cx.ranks.root()) return out;  // one fit, on the root (docs/scaling.md); the others wait at the stage's end
  const std::string start = utc_now();
  const ScenarioConfig base = stage_config(cx, st);
  // A synthetic bench test (designed first for the stage's actuator when the
  // stage says design: true) of the stage's actuator scaled by truth_factor,
  // fitted from the stage's actuator scaled by initial_factor (both read and
  // checked when the study was loaded).
  SyntheticBenchOptions bench = st.fit.bench;
  ExpectedErrors expected;
  std::string design_file;
  BenchDesign design;
  if (st.fit.design) {
    BenchDesignOptions d = st.fit.design_options;
    d.threads = cx.opt.threads;
    design = design_bench(base.actuator, d);
    if (!design.feasible) throw ConfigError("stage " + st.name + ": design: " + design.status);
    // The designed excitation, with the stage's own noise, glitches and seed.
    const SyntheticBenchOptions keep = bench;
    bench = design.bench;
    bench.noise = keep.noise;
    bench.force_noise = keep.force_noise;
    bench.glitches = keep.glitches;
    bench.glitch_size = keep.glitch_size;
    bench.seed = keep.seed;
    for (std::size_t j = 0; j < 3; ++j) expected.emplace_back(design.names[j], design.expected_std_error[j]);
    design_file = design_text(design, d.limits);
  }
  const ActuatorParams truth = scaled_start(base.actuator, st.fit.truth_factor);
  const BenchRecord rec = make_synthetic_bench(truth, bench);
  const FittedActuator f = fit_actuator_record(rec, st.fit.fit_options(base.actuator), "a synthetic bench test of study " +
                                               cx.spec.name + ", stage " + st.name, truth, expected);
  if (!usable(f.result.status)) out.failed = 1;
  const std::string stem = cx.dir + "/" + st.name;
  const FitFiles paths{stem + ".csv", stem + "_actuator.yaml", stem + "_outliers.csv"};
  AtomicFileSet files;
  add_fit_files(files, paths, f);
  files.add(stem + "_bench.csv", bench_csv_text(rec));  // the record fitted, as raisc bench-data writes it
  if (!design_file.empty()) files.add(stem + "_design.yaml", design_file);
  files.commit();
  out.files = {paths.report, stem + "_bench.csv", paths.outliers};
  if (!design_file.empty()) out.files.push_back(stem + "_design.yaml");
  if (usable(f.result.status)) out.files.push_back(paths.actuator);
  write_sidecar(cx, st, paths.report, hash, start, 1, out.failed, base, out.files);
  return out;
}

StageOutcome run_classifier(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  const std::string start = utc_now();
  ClassifierTrainingConfig t = st.classifier;  // read and checked when the study was loaded
  t.base = stage_config(cx, st);
  t.gains = read_controller_database(st.database(cx.dir));
  t.threads = cx.opt.threads;
  t.ranks = &cx.ranks;  // every rank trains the same model, the runs spread over them
  t.load = &cx.load;
  if (cx.opt.progress) t.progress = [&](std::size_t done, std::size_t total) { cx.opt.progress(st.name, done, total); };
  YAML::Node prov;
  prov["stage_hash"] = hash;
  const TrainedClassifier c = train_classifier(t, prov);
  if (!cx.ranks.root()) return out;  // the root writes the stage's files
  const std::string stem = cx.dir + "/" + st.name;
  const ClassifierFiles paths{stem + ".yaml",     stem + ".csv",           stem + "_fig6a.csv",
                              stem + "_roc.csv",  stem + "_confusion.csv", stem + "_validation.csv"};
  AtomicFileSet files;
  add_classifier_files(files, paths, c);
  files.commit();
  out.files = {paths.scores, paths.model, paths.fig6a, paths.roc, paths.confusion, paths.validation};
  write_sidecar(cx, st, paths.scores, hash, start, 1, 0, t.base, out.files);  // last: the stage is complete
  return out;
}

StageOutcome run_classifier_robustness(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string start = utc_now();
  RobustnessGrid g = st.robustness;  // read and checked when the study was loaded
  g.threads = cx.opt.threads;
  g.ranks = &cx.ranks;
  g.load = &cx.load;
  if (cx.opt.progress) g.progress = [&](std::size_t done, std::size_t total) { cx.opt.progress(st.name, done, total); };
  const ScenarioConfig base = stage_config(cx, st);
  const std::string db_file = st.database(cx.dir);
  const ControllerDatabase db = db_file.empty() ? ControllerDatabase{} : read_controller_database(db_file);
  const auto models = robustness_models(load_classifier(cx.dir + "/" + st.classifier_from + ".yaml"), base.vehicle);
  const auto cells = evaluate_robustness(base, db, {&models[0], &models[1]}, g);
  out.cases = g.cells();
  for (const auto& c : cells) out.failed += c.status != "ok" && c.method == models[0].method;
  if (!cx.ranks.root()) return out;
  const std::string stem = cx.dir + "/" + st.name;
  AtomicFileSet files;
  files.add(stem + ".csv", robustness_csv(cells));
  files.commit();
  out.files = {stem + ".csv"};
  std::cerr << "[" << st.name << "] " << robustness_summary(cells);
  write_sidecar(cx, st, stem + ".csv", hash, start, g.cells(), out.failed, base, out.files);
  return out;
}

namespace {

/// A stage of one case whose files are `files` (written): NAME.csv names
/// them (relative to it), each carries the stage's sidecar, NAME.csv's last
/// (the stage is complete).
void commit_file_stage(StageContext& cx, const StudyStage& st, const std::string& hash, const std::string& start,
                       StageOutcome& r) {
  r.cases = 1;
  const std::string marker = cx.dir + "/" + st.name + ".csv";
  std::ostringstream m;
  m << "file\n";
  for (const auto& f : r.files) m << std::filesystem::path(f).filename().string() << '\n';
  write_file_atomically(marker, [&](std::ostream& o) { o << m.str(); });
  for (const auto& f : r.files) write_sidecar(cx, st, f, hash, start, 1, 0, cx.spec.base);
  write_sidecar(cx, st, marker, hash, start, 1, 0, cx.spec.base, r.files);
}

}  // namespace

StageOutcome run_paper_tables(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome r = outcome_of(st);
  if (!cx.ranks.root()) return r;  // reads and writes files: the root's
  r.files = write_paper_tables(cx.dir, st.tables);
  commit_file_stage(cx, st, hash, utc_now(), r);  // every paper table carries its provenance
  return r;
}

StageOutcome run_report_stage(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome r = outcome_of(st);
  if (!cx.ranks.root()) return r;  // reads and writes files: the root's
  if (auto why = report_unavailable(); !why.empty()) throw ConfigError("stage " + st.name + ": " + why);
  const std::string start = utc_now();
  const std::string report = cx.dir + "/report.html";
  if (const int code = run_report(cx.dir, report); code != 0)
    throw std::runtime_error("stage " + st.name + ": the report failed (exit " + std::to_string(code) + ", its message above)");
  r.files = {report};
  commit_file_stage(cx, st, hash, start, r);
  return r;
}

std::string plan_pareto(const StudySpec&, const StudyStage& st, std::size_t& sims) {
  const std::size_t roads = st.pareto.roads.size();
  const auto n = static_cast<std::size_t>(static_cast<double>(roads) * st.pareto.runs_per_road());
  sims += n;
  return ": " + std::to_string(roads) + " road classes, " +
         (st.pareto.model == "h2" ? std::string("closed form") : std::to_string(n) + " simulations");
}

std::string plan_tune(const StudySpec&, const StudyStage& st, std::size_t& sims) {
  const std::size_t roads = st.tune.roads.size();
  const TuneOptions& t = st.tune.tune;
  const long per_road = t.optimizer == "pso" || t.budget == 0 ? static_cast<long>(t.pso.swarm) * t.pso.iterations : t.budget;
  const std::size_t n = roads * static_cast<std::size_t>(per_road * t.realisations);
  sims += n;
  return ": " + std::to_string(roads) + " road classes, " + std::to_string(n) + " simulations";
}

}  // namespace raisc
