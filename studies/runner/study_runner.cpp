#include "studies/runner/study_runner.hpp"

#include "studies/runner/output_lock.hpp"
#include "studies/runner/stage_journal.hpp"
#include "studies/workflow/paper_tables.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/io/run_environment.hpp"
#include "core/signal/welch_psd.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/stats/sample_summary.hpp"
#include "studies/runner/stage_kinds.hpp"
#include "studies/workflow/classifier_workflow.hpp"
#include "studies/workflow/fit_workflow.hpp"
#include "studies/workflow/tune_workflow.hpp"

namespace raisc {

namespace fs = std::filesystem;

namespace {

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << n;
  return em.c_str();
}

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string value_text(const YAML::Node& n) {
  std::string s = n.IsScalar() ? n.Scalar() : yaml_text(n);
  for (auto& c : s)
    if (c == ',' || c == '\n') c = ';';
  return s;
}

StageOutcome outcome_of(const StudyStage& st) {
  StageOutcome o;
  o.name = st.name;
  o.kind = st.kind;
  return o;
}

}  // namespace

struct StageContext {
  const StudySpec& spec;
  const StudyRunOptions& opt;
  std::string dir;
  std::map<std::string, std::string> hashes;  // stage -> content hash
  std::string study_hash;
};

namespace {

using Context = StageContext;

void write_sidecar(const Context& cx, const StudyStage& st, const std::string& table, const std::string& hash,
                   const std::string& start, std::size_t cases, std::size_t failed, const ScenarioConfig& resolved,
                   const std::vector<std::string>& files = {}) {
  ScenarioConfig r = resolved;
  std::ostringstream j;
  j << "{\n  \"raisc_version\": " << json_string(raisc_version()) << ",\n  \"git_commit\": "
    << json_string(raisc_git_commit()) << ",\n  \"study_file\": " << json_string(cx.spec.file)
    << ",\n  \"study_hash\": " << json_string(cx.study_hash) << ",\n  \"study\": " << json_string(cx.spec.name)
    << ",\n  \"profile\": " << json_string(cx.spec.profile) << ",\n  \"study_seed\": " << cx.spec.seed
    << ",\n  \"stage\": " << json_string(st.name) << ",\n  \"kind\": " << json_string(st.kind)
    << ",\n  \"stage_hash\": " << json_string(hash) << ",\n  \"seeds\": \"per case in the table's seed column, "
    << "derive_seed(study_seed, stage, case)\",\n  \"threads\": "
    << (cx.opt.threads > 0 ? cx.opt.threads : omp_get_max_threads()) << ",\n  \"start_utc\": " << json_string(start)
    << ",\n  \"end_utc\": " << json_string(utc_now()) << ",\n  \"host\": " << json_string(host_name())
    << ",\n  \"cases\": " << cases << ",\n  \"failed_cases\": " << failed;
  if (!files.empty()) {
    // The stage's outputs: a stage counts as cached only when all exist.
    j << ",\n  \"files\": [";
    for (std::size_t i = 0; i < files.size(); ++i)
      j << (i ? ", " : "") << json_string(fs::path(files[i]).filename().string());
    j << "]";
  }
  j
    << ",\n  \"resolved_configuration\": " << json_string(yaml_text(resolved_yaml(r))) << "\n}\n";
  write_file_atomically(table + ".json", [&](std::ostream& o) { o << j.str(); });
}

/// The stage's sidecar (written last, after every output) names this hash,
/// and every output file it lists is there.
bool cached(const std::string& table, const std::string& hash) {
  if (!fs::exists(table) || !fs::exists(table + ".json")) return false;
  const std::string side = read_file(table + ".json");
  if (side.find("\"stage_hash\": \"" + hash + "\"") == std::string::npos) return false;
  const auto f = side.find("\"files\": [");
  if (f == std::string::npos) return true;
  const auto end = side.find(']', f);
  const fs::path dir = fs::path(table).parent_path();
  for (std::size_t q = side.find('"', f + 9); q != std::string::npos && q < end; q = side.find('"', q + 1)) {
    const auto q2 = side.find('"', q + 1);
    if (q2 == std::string::npos || q2 > end) return false;
    if (!fs::exists(dir / side.substr(q + 1, q2 - q - 1))) return false;
    q = q2;
  }
  return true;
}

/// What a stage consumes from earlier stages, read once per stage: the
/// study base with the fitted actuator applied, and the controller database.
struct StageInputs {
  ScenarioConfig base;
  std::optional<ControllerDatabase> db;
};

StageInputs load_stage_inputs(const Context& cx, const StudyStage& st) {
  StageInputs in{cx.spec.base, std::nullopt};
  ConfigSources src;
  if (!st.actuator_from.empty()) load_yaml_file(cx.dir + "/" + st.actuator_from + "_actuator.yaml", in.base, src);
  if (!st.database(cx.dir).empty() && st.classifier_from.empty()) in.db = read_controller_database(st.database(cx.dir));
  return in;
}

/// Base of a stage before its cases: the study base, a fitted actuator, the
/// gain set for the road class (or, for RAISC, the database and classifier).
ScenarioConfig stage_base(const Context& cx, const StudyStage& st, const StageInputs& in,
                          const std::string& road_class_hint) {
  ScenarioConfig cfg = in.base;
  ConfigSources src;
  if (in.db) {
    RoadConfig road = cfg.road;
    if (!road_class_hint.empty()) road.road_class = road_class_hint;
    apply_gain_set(*in.db, choose_gain_set(*in.db, st.gain_set, road), cfg, src);
  }
  if (!st.classifier_from.empty()) {
    // RAISC: the whole database and the classifier model.
    apply_value("controller.type", YAML::Node("raisc"), {cx.spec.file, 0, 0}, cfg, src);
    if (!st.database(cx.dir).empty())
      apply_value("controller.database", YAML::Node(st.database(cx.dir)), {cx.spec.file, 0, 0}, cfg, src);
    apply_value("controller.classifier", YAML::Node(cx.dir + "/" + st.classifier_from + ".yaml"), {cx.spec.file, 0, 0}, cfg, src);
  }
  return cfg;
}

ScenarioConfig stage_base(const Context& cx, const StudyStage& st, const std::string& road_class_hint) {
  return stage_base(cx, st, load_stage_inputs(cx, st), road_class_hint);
}

StageOutcome run_simulate(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string table = cx.dir + "/" + st.name + ".csv";
  const std::string start = utc_now();
  const auto cases = expand_cases(cx.spec, st);
  out.cases = cases.size();
  const StageInputs inputs = load_stage_inputs(cx, st);
  StageJournal journal(cx.dir + "/.journal/" + st.name + ".csv", st.name, hash, cx.opt.resume, cases.size());
  if (!journal.notice().empty()) std::cerr << "raisc run: stage " << st.name << ": " << journal.notice() << "\n";
  std::map<std::size_t, std::string> rows = journal.rows();
  out.resumed = rows.size();
  std::vector<std::size_t> todo;
  for (const auto& c : cases)
    if (!rows.count(c.index)) todo.push_back(c.index);
  std::size_t done = rows.size();
  std::vector<std::string> new_rows(cases.size());
  std::vector<std::string> extras(cases.size());
  const int threads = cx.opt.threads > 0 ? cx.opt.threads : omp_get_max_threads();
  // One case: its table row, and the PSD / trace lines of a replicate-0 case.
  auto run_case = [&](const StudyCase& c, std::string& row_text, std::string& extra_text) {
    std::ostringstream row;
    row << std::setprecision(9) << c.index << ',' << c.replicate << ',' << c.seed << ',';
    std::string status, message, metrics;
    try {
      // The gain set follows the case's road class, so the case is resolved
      // once to find it, then built on the stage base with the gains.
      std::string road_class;
      if (!st.database(cx.dir).empty()) road_class = case_config(cx.spec, st, c).road.road_class;
      ScenarioConfig cfg = stage_base(cx, st, inputs, road_class);
      ConfigSources src;
      for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, cfg, src);
      for (const auto& [k, v] : c.assignments) apply_value(k, v, {cx.spec.file, 0, 0}, cfg, src);
      cfg.simulation.seed = c.seed;
      std::optional<DesignModel> design;
      if (st.design_nominal) {
        ScenarioConfig nominal = stage_base(cx, st, inputs, road_class);
        ConfigSources s2;
        for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, nominal, s2);
        design = DesignModel{nominal.vehicle, nominal.actuator};
      }
      const bool extra = c.replicate == 0 && (st.psd || st.trace);
      Trace trace;
      if (extra) cfg.simulation.trace_decimation = std::max(1, static_cast<int>(std::lround(1.0 / (400.0 * cfg.simulation.dt))));
      const ScenarioRun r = run_scenario(cfg, extra ? &trace : nullptr, design);
      if (extra) {
        std::ostringstream ex;
        ex << std::setprecision(7);
        if (st.psd) {
          std::vector<double> acc;
          const double settle = cfg.simulation.settle_time;
          for (const auto& tr : trace.rows)
            if (tr.t >= settle) acc.push_back(tr.body_acc);
          const double fs = 1.0 / (cfg.simulation.dt * cfg.simulation.trace_decimation);
          if (acc.size() >= 512) {
            const Psd psd = welch_psd(acc, fs, 512);
            for (std::size_t k = 1; k < psd.frequency.size() && psd.frequency[k] <= 50.0; ++k)
              ex << "psd," << c.index << ',' << psd.frequency[k] << ',' << psd.density[k] << '\n';
          }
        }
        if (st.trace)
          for (const auto& tr : trace.rows) ex << "trace," << c.index << ',' << trace_csv_row(tr, 7) << '\n';
        extra_text = ex.str();
      }
      metrics = metric_columns_row(r.result.metrics);
      status = to_string(r.result.status);
      message = r.result.message;
    } catch (const ConfigError& e) {
      status = to_string(SimStatus::invalid);
      message = e.what();
      metrics = metric_columns_blank();
    } catch (const std::exception& e) {
      // Not the input's fault: still a row with a status, never a crash.
      status = to_string(SimStatus::error);
      message = e.what();
      metrics = metric_columns_blank();
    }
    row << status;
    for (const auto& [k, v] : c.assignments) row << ',' << value_text(v);
    row << ',' << metrics << ',' << csv_field(message);
    row_text = row.str();
  };
  std::exception_ptr journal_error;  // a failed journal write stops the stage after the loop
  int stop = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long t = 0; t < static_cast<long>(todo.size()); ++t) {
    int stopped;
#pragma omp atomic read
    stopped = stop;
    if (stopped) continue;
    const StudyCase& c = cases[todo[static_cast<std::size_t>(t)]];
    run_case(c, new_rows[c.index], extras[c.index]);
#pragma omp critical(raisc_journal)
    {
      try {
        if (!journal_error) journal.append(c.index, new_rows[c.index]);
        ++done;
        if (cx.opt.progress) cx.opt.progress(st.name, done, cases.size());
      } catch (...) {
        if (!journal_error) journal_error = std::current_exception();
#pragma omp atomic write
        stop = 1;
      }
    }
  }
  if (journal_error) std::rethrow_exception(journal_error);
  for (std::size_t i : todo) rows[i] = new_rows[i];
  if (!st.compare_to.empty()) {
    // Eq (43) per case against the same case of the reference stage (same
    // road): a column before the message; empty when either run failed.
    std::ifstream in(cx.dir + "/" + st.compare_to + ".csv");
    std::string line;
    std::getline(in, line);
    const auto split = [](const std::string& l) {
      std::vector<std::string> f;
      std::stringstream ss(l);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      return f;
    };
    const auto head = split(line);
    const auto col = [&](const std::string& name) {
      const auto it = std::find(head.begin(), head.end(), name);
      if (it == head.end()) throw ConfigError(cx.dir + "/" + st.compare_to + ".csv: no column " + name);
      return static_cast<std::size_t>(it - head.begin());
    };
    const std::size_t ci = col("case"), si = col("status"), ri = col("rms_body_acc_m_s2");
    std::map<std::size_t, double> ref;
    while (std::getline(in, line)) {
      const auto f = split(line);
      double v, c;
      if (f.size() > ri && f[si] == "ok" && parse_csv_number(f[ci], c) && parse_csv_number(f[ri], v) && v > 0)
        ref[static_cast<std::size_t>(c)] = v;
    }
    const std::size_t ours = 4 + st.swept_paths().size();
    for (auto& [i, r] : rows) {
      const auto f = split(r);
      double a;
      CsvRow d(9);
      if (f.size() > ours && f[3] == "ok" && ref.count(i) && parse_csv_number(f[ours], a)) d << 100.0 * (1.0 - a / ref[i]);
      else d.blank();
      const auto last = r.rfind(',');
      r = r.substr(0, last) + "," + d.str() + r.substr(last);
    }
  }
  std::ostringstream tab;
  tab << simulate_table_header(st) << '\n';
  for (const auto& [i, r] : rows) {
    tab << r << '\n';
    if (r.find(",ok,") == std::string::npos) ++out.failed;
  }
  write_file_atomically(table, [&](std::ostream& o) { o << tab.str(); });
  out.files.push_back(table);
  if (st.psd || st.trace) {
    // Cases finished before a resume have their rows in the journal but not
    // their extras: rerun those (deterministic) for the PSD and trace files.
    for (const auto& c : cases)
      if (c.replicate == 0 && extras[c.index].empty()) {
        std::string unused;
        run_case(c, unused, extras[c.index]);
      }
    std::ostringstream ps, ts;
    ps << "case,frequency_hz,psd_m2_s4_per_hz\n";
    ts << "case," << trace_csv_header() << '\n';
    for (const auto& e : extras) {
      std::stringstream ss(e);
      for (std::string line; std::getline(ss, line);) {
        if (line.rfind("psd,", 0) == 0) ps << line.substr(4) << '\n';
        else if (line.rfind("trace,", 0) == 0) ts << line.substr(6) << '\n';
      }
    }
    if (st.psd) {
      const std::string p = cx.dir + "/" + st.name + "_psd.csv";
      write_file_atomically(p, [&](std::ostream& o) { o << ps.str(); });
      out.files.push_back(p);
    }
    if (st.trace) {
      const std::string p = cx.dir + "/" + st.name + "_trace.csv";
      write_file_atomically(p, [&](std::ostream& o) { o << ts.str(); });
      out.files.push_back(p);
    }
  }
  if (st.summary) {
    // Groups of replicates: the cases with the same swept values.
    const std::size_t R = static_cast<std::size_t>(st.replicates);
    std::ostringstream su;
    su << std::setprecision(9) << "group";
    for (const auto& p : st.swept_paths()) su << ',' << p;
    su << ",replicates,ok";
    const auto& names = summary_metrics();
    for (const auto& m : names) su << ',' << m << "_mean," << m << "_ci95";
    su << '\n';
    // The summarised metrics' places in a row: after case, replicate, seed,
    // status and the swept values, in metric_columns() order.
    const std::size_t m0 = 4 + st.swept_paths().size();
    std::vector<std::size_t> idx;
    for (const auto& name : names)
      for (std::size_t k = 0; k < metric_columns().size(); ++k)
        if (name == metric_columns()[k].name) idx.push_back(m0 + k);
    const std::size_t nm = idx.size(), last = idx.empty() ? m0 : *std::max_element(idx.begin(), idx.end());
    for (std::size_t g = 0; g * R < cases.size(); ++g) {
      std::vector<std::vector<double>> cols(nm);
      int ok = 0;
      for (std::size_t r = 0; r < R; ++r) {
        std::stringstream ss(rows[g * R + r]);
        std::vector<std::string> f;
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        // A row that is not ok, or not a complete row of numbers, is not summarised.
        if (f.size() <= last || f[3] != "ok") continue;
        std::vector<double> v(nm);
        bool numeric = true;
        for (std::size_t k = 0; k < nm; ++k) numeric = numeric && parse_csv_number(f[idx[k]], v[k]) && std::isfinite(v[k]);
        if (!numeric) continue;
        ++ok;
        for (std::size_t k = 0; k < nm; ++k) cols[k].push_back(v[k]);
      }
      su << g;
      for (const auto& [k, v] : cases[g * R].assignments) su << ',' << value_text(v);
      su << ',' << R << ',' << ok;
      for (const auto& c : cols) {
        const auto s = summarize(c);
        su << ',' << s.mean << ',' << s.ci95_half;
      }
      su << '\n';
    }
    const std::string sp = cx.dir + "/" + st.name + "_summary.csv";
    write_file_atomically(sp, [&](std::ostream& o) { o << su.str(); });
    write_sidecar(cx, st, sp, hash, start, cases.size(), out.failed, stage_base(cx, st, inputs, ""));
    out.files.push_back(sp);
  }
  write_sidecar(cx, st, table, hash, start, cases.size(), out.failed, stage_base(cx, st, inputs, ""), out.files);
  journal.remove();
  return out;
}

/// A stage's base with its set: applied.
ScenarioConfig stage_config(const Context& cx, const StudyStage& st) {
  ScenarioConfig base = stage_base(cx, st, "");
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, base, src);
  return base;
}

StageOutcome run_tune(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string start = utc_now();
  TuneOptions t = st.tune.tune;  // read and checked when the study was loaded
  const std::vector<std::string>& roads = st.tune.roads;
  t.threads = cx.opt.threads;
  if (auto e = t.validate(); !e.empty()) throw ConfigError(cx.spec.file + ": stage " + st.name + ": " + e);
  // One journal row per tuned road class: its rows of every file.
  StageJournal journal(cx.dir + "/.journal/" + st.name + ".csv", st.name, hash, cx.opt.resume, roads.size());
  if (!journal.notice().empty()) std::cerr << "raisc run: stage " << st.name << ": " << journal.notice() << "\n";
  const ScenarioConfig base = stage_config(cx, st);
  out.cases = roads.size();
  std::vector<TunedRoad> tuned;
  for (std::size_t ri = 0; ri < roads.size(); ++ri) {
    if (const auto it = journal.rows().find(ri); it != journal.rows().end()) {
      tuned.push_back(TunedRoad::from_payload(it->second));
      ++out.resumed;
    } else {
      tuned.push_back(tune_road(base, roads[ri], t));
      journal.append(ri, tuned.back().payload());
    }
    if (!tuned.back().feasible) ++out.failed;
    if (cx.opt.progress) cx.opt.progress(st.name, ri + 1, roads.size());
  }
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
  journal.remove();
  return out;
}

StageOutcome run_fit(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  const std::string start = utc_now();
  const ScenarioConfig base = stage_config(cx, st);
  // A synthetic bench test of the stage's actuator, fitted from a start off
  // by the stage's factor (read and checked when the study was loaded).
  const BenchRecord rec = make_synthetic_bench(base.actuator, st.fit.bench);
  const FittedActuator f = fit_actuator_record(rec, st.fit.fit_options(base.actuator), "a synthetic bench test of study " +
                                               cx.spec.name + ", stage " + st.name, base.actuator);
  if (f.result.status != FitStatus::ok) out.failed = 1;
  const std::string stem = cx.dir + "/" + st.name;
  const FitFiles paths{stem + ".csv", stem + "_actuator.yaml"};
  AtomicFileSet files;
  add_fit_files(files, paths, f);
  files.add(stem + "_bench.csv", bench_csv_text(rec));  // the record fitted, as raisc bench-data writes it
  files.commit();
  out.files = {paths.report, stem + "_bench.csv"};
  if (f.result.status != FitStatus::not_identifiable) out.files.push_back(paths.actuator);
  write_sidecar(cx, st, paths.report, hash, start, 1, out.failed, base, out.files);
  return out;
}

StageOutcome run_classifier(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  const std::string start = utc_now();
  ClassifierTrainingConfig t = st.classifier;  // read and checked when the study was loaded
  t.base = stage_config(cx, st);
  t.gains = read_controller_database(st.database(cx.dir));
  t.threads = cx.opt.threads;
  YAML::Node prov;
  prov["stage_hash"] = hash;
  const TrainedClassifier c = train_classifier(t, prov);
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

StageOutcome run_paper_tables(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome r = outcome_of(st);
  r.files = write_paper_tables(cx.dir, st.tables.t4_replicates, st.tables.t5_replicates);
  r.cases = 1;
  const std::string marker = cx.dir + "/" + st.name + ".csv";
  std::ostringstream m;
  m << "file\n";
  for (const auto& f : r.files) m << f << '\n';
  write_file_atomically(marker, [&](std::ostream& o) { o << m.str(); });
  const std::string start = utc_now();
  for (const auto& f : r.files)  // every paper table carries its provenance
    write_sidecar(cx, st, f, hash, start, 1, 0, cx.spec.base);
  write_sidecar(cx, st, marker, hash, start, 1, 0, cx.spec.base, r.files);  // last: the stage is complete
  return r;
}

std::string plan_simulate(const StudySpec& s, const StudyStage& st, std::size_t& sims) {
  const auto n = expand_cases(s, st).size();
  sims += n;
  std::string line = ": " + std::to_string(n) + " cases (" + std::to_string(st.replicates) + " replicates each)";
  const auto sw = st.swept_paths();
  if (!sw.empty()) {
    line += ", sweeping";
    for (const auto& p : sw) line += " " + p;
  }
  return line;
}

std::string plan_tune(const StudySpec&, const StudyStage& st, std::size_t& sims) {
  const std::size_t roads = st.tune.roads.size();
  const TuneOptions& t = st.tune.tune;
  const long per_road = t.optimizer == "pso" || t.budget == 0 ? static_cast<long>(t.pso.swarm) * t.pso.iterations : t.budget;
  const std::size_t n = roads * static_cast<std::size_t>(per_road * t.realisations);
  sims += n;
  return ": " + std::to_string(roads) + " road classes, " + std::to_string(n) + " simulations";
}

std::vector<StageKind> build_stage_kinds() {
  std::vector<StageKind> v;
  v.push_back({"simulate", "", "closed-loop runs, one per case of the sweep", "",
               [](StudyStage&, FieldRegistry&) {}, [](const StudyStage&) { return std::string(); }, plan_simulate,
               run_simulate});
  v.push_back({"tune", "tune", "a controller's gains per road class (studies/workflow/tune_workflow.hpp)",
               "controller database", [](StudyStage& st, FieldRegistry& r) { st.tune.describe(r); },
               [](const StudyStage& st) { return st.tune.validate(); }, plan_tune, run_tune});
  v.push_back({"fit-actuator", "fit", "the actuator fitted to a synthetic bench test (studies/workflow/fit_workflow.hpp)",
               "fitted actuator", [](StudyStage& st, FieldRegistry& r) { st.fit.describe(r); },
               [](const StudyStage& st) { return st.fit.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) { return std::string(": 1 fit"); }, run_fit});
  v.push_back({"train-classifier", "classifier", "the road classifier (studies/workflow/classifier_workflow.hpp)",
               "classifier", [](StudyStage& st, FieldRegistry& r) { describe_classifier_training(st.classifier, r); },
               [](const StudyStage& st) { return st.classifier.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) {
                 return std::string(": insensitive index, training, testing and validation runs");
               },
               run_classifier});
  v.push_back({"paper-tables", "tables", "the paper's tables from the paper study's stages (studies/workflow/paper_tables.hpp)",
               "", [](StudyStage& st, FieldRegistry& r) { st.tables.describe(r); },
               [](const StudyStage& st) { return st.tables.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) { return std::string(": tables and figures"); },
               run_paper_tables});
  return v;
}

}  // namespace

const std::vector<StageKind>& stage_kinds() {
  static const std::vector<StageKind> v = build_stage_kinds();
  return v;
}

const StageKind* find_stage_kind(const std::string& name) {
  for (const auto& k : stage_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::string simulate_table_header(const StudyStage& st) {
  std::string h = "case,replicate,seed,status";
  for (const auto& p : st.swept_paths()) h += "," + p;
  h += "," + metric_columns_header();
  if (!st.compare_to.empty()) h += ",rms_body_acc_decrease_pct";
  return h + ",message";
}

StudyOutcome run_study(const StudySpec& s, const StudyRunOptions& o) {
  Context cx{s, o, o.out_dir.empty() ? "results/" + s.name : o.out_dir, {}, content_hash(read_file(s.file))};
  fs::create_directories(cx.dir);
  const OutputLock lock(cx.dir);  // one run per output directory
  StudyOutcome out;
  ScenarioConfig base = s.base;
  const std::string base_text = yaml_text(resolved_yaml(base));
  for (const auto& st : s.stages) {
    // The build's commit is part of the key: a new commit recomputes every stage.
    std::string key = yaml_text(st.node) + "\n" + base_text + "\n" + s.profile + "\n" + raisc_version() + "\n" +
                      raisc_git_commit();
    for (const auto& d : st.needs) key += "\n" + cx.hashes[d];
    if (!st.gains_file.empty()) key += "\n" + content_hash(read_file(st.gains_file));  // an edited database recomputes
    const std::string hash = content_hash(key);
    cx.hashes[st.name] = hash;
    const std::string table = cx.dir + "/" + st.name + ".csv";
    if (cached(table, hash)) {
      StageOutcome c = outcome_of(st);
      c.cached = true;
      c.files.push_back(table);
      out.stages.push_back(c);
      continue;
    }
    StageOutcome r = find_stage_kind(st.kind)->run(cx, st, hash);
    out.any_failed = out.any_failed || r.failed > 0;
    out.stages.push_back(r);
  }
  return out;
}

std::string describe_study_plan(const StudySpec& s) {
  std::ostringstream os;
  os << "study " << s.name << " (" << s.file << ")" << (s.profile.empty() ? "" : ", profile " + s.profile)
     << ", seed " << s.seed << "\n";
  std::size_t sims = 0;
  for (const auto& st : s.stages) {
    os << "  stage " << st.name << " [" << st.kind << "]";
    if (!st.needs.empty()) {
      os << " needs";
      for (const auto& n : st.needs) os << ' ' << n;
    }
    os << find_stage_kind(st.kind)->plan(s, st, sims);
    os << "\n";
  }
  os << "  about " << sims << " closed-loop simulations in all\n";
  return os.str();
}

}  // namespace raisc
