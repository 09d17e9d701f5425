#include "studies/runner/study_runner.hpp"

#include "studies/runner/output_lock.hpp"
#include "studies/runner/paper_tables.hpp"
#include "studies/runner/stage_journal.hpp"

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

#include "core/classify/classifier_training.hpp"
#include "core/config/build_info.hpp"
#include "core/config/config_error.hpp"
#include "core/config/yaml_config.hpp"
#include "core/control/controller_database.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/run_environment.hpp"
#include "core/signal/welch_psd.hpp"
#include "core/simulation/run_scenario.hpp"
#include "core/stats/sample_summary.hpp"
#include "optimize/fitting/actuator_fit.hpp"
#include "optimize/tuning/tune_controller.hpp"

namespace raisc {

namespace fs = std::filesystem;

namespace {

const char* kMetricColumns =
    "rms_body_acc_m_s2,rms_body_acc_wk_m_s2,max_abs_stroke_m,rms_stroke_m,max_abs_force_N,rms_force_N,"
    "max_tire_load_ratio,rms_tire_load_ratio,rms_wheel_acc_m_s2,constraints_ok";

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

std::string clean(std::string s) {
  for (auto& c : s)
    if (c == ',' || c == '\n' || c == '"') c = ';';
  return s;
}

StageOutcome outcome_of(const StudyStage& st) {
  StageOutcome o;
  o.name = st.name;
  o.kind = st.kind;
  return o;
}

struct Context {
  const StudySpec& spec;
  const StudyRunOptions& opt;
  std::string dir;
  std::map<std::string, std::string> hashes;  // stage -> content hash
  std::string study_hash;
};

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
  if (!st.gains_from.empty() && st.classifier_from.empty())
    in.db = read_controller_database(cx.dir + "/" + st.gains_from + ".yaml");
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
    if (!st.gains_from.empty())
      apply_value("controller.database", YAML::Node(cx.dir + "/" + st.gains_from + ".yaml"), {cx.spec.file, 0, 0}, cfg, src);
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
      if (!st.gains_from.empty()) road_class = case_config(cx.spec, st, c).road.road_class;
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
          for (const auto& tr : trace.rows)
            ex << "trace," << c.index << ',' << tr.t << ',' << tr.road << ',' << tr.road_class << ',' << tr.controller_mode
               << ',' << tr.body_acc << ',' << tr.stroke << ',' << tr.fa << ',' << tr.tire_load_ratio << '\n';
        extra_text = ex.str();
      }
      const Metrics& m = r.result.metrics;
      std::ostringstream ms;
      ms << std::setprecision(9) << m.rms_body_acc << ',' << m.rms_body_acc_wk << ',' << m.max_abs_stroke << ','
         << m.rms_stroke << ',' << m.max_abs_force << ',' << m.rms_force << ',' << m.max_tire_load_ratio << ','
         << m.rms_tire_load_ratio << ',' << m.rms_wheel_acc << ',' << (m.constraints_ok ? "true" : "false");
      metrics = ms.str();
      status = to_string(r.result.status);
      message = r.result.message;
    } catch (const ConfigError& e) {
      status = "invalid";
      message = e.what();
      metrics = ",,,,,,,,,false";
    } catch (const std::exception& e) {
      // Not the input's fault: still a row with a status, never a crash.
      status = "error";
      message = e.what();
      metrics = ",,,,,,,,,false";
    }
    row << status;
    for (const auto& [k, v] : c.assignments) row << ',' << value_text(v);
    row << ',' << metrics << ',' << clean(message);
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
    ts << "case,t_s,road_m,true_class,controller_mode,body_acc_m_s2,stroke_m,force_N,tire_load_ratio\n";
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
    for (const char* m : {"rms_body_acc_m_s2", "rms_body_acc_wk_m_s2", "max_abs_stroke_m", "max_abs_force_N",
                          "max_tire_load_ratio"})
      su << ',' << m << "_mean," << m << "_ci95";
    su << '\n';
    const std::size_t nsw = st.swept_paths().size();
    for (std::size_t g = 0; g * R < cases.size(); ++g) {
      std::vector<std::vector<double>> cols(5);
      int ok = 0;
      for (std::size_t r = 0; r < R; ++r) {
        std::stringstream ss(rows[g * R + r]);
        std::vector<std::string> f;
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        const std::size_t m0 = 4 + nsw;
        const std::size_t idx[5] = {m0, m0 + 1, m0 + 2, m0 + 4, m0 + 6};
        // A row that is not ok, or not a complete row of numbers, is not summarised.
        if (f.size() <= m0 + 6 || f[3] != "ok") continue;
        double v[5];
        bool numeric = true;
        for (int k = 0; k < 5; ++k) numeric = numeric && parse_csv_number(f[idx[k]], v[k]) && std::isfinite(v[k]);
        if (!numeric) continue;
        ++ok;
        for (int k = 0; k < 5; ++k) cols[static_cast<std::size_t>(k)].push_back(v[k]);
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

StageOutcome run_tune(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string start = utc_now();
  TuneOptions t = st.tune;  // parsed and checked when the study was loaded
  const std::vector<std::string>& roads = st.tune_roads;
  t.threads = cx.opt.threads;
  if (auto e = t.validate(); !e.empty()) throw ConfigError(cx.spec.file + ": stage " + st.name + ": " + e);
  // One journal row per tuned road class: the result as one line of flow YAML.
  StageJournal journal(cx.dir + "/.journal/" + st.name + ".csv", st.name, hash, cx.opt.resume, roads.size());
  if (!journal.notice().empty()) std::cerr << "raisc run: stage " << st.name << ": " << journal.notice() << "\n";
  ControllerDatabase db;
  std::ostringstream tab;
  tab << std::setprecision(9) << "road,tune_seed,status,objective,feasible,held_out_rms_body_acc,held_out_passive_rms_body_acc";
  ScenarioConfig base = stage_base(cx, st, "");
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, base, src);
  db.controller = base.controller.type;
  for (const auto& r : base.controller.gain_ranges()) tab << ',' << r.key;
  tab << '\n';
  out.cases = roads.size();
  std::size_t done = 0;
  for (std::size_t ri = 0; ri < roads.size(); ++ri) {
    const std::string& road = roads[ri];
    std::string payload;
    if (const auto it = journal.rows().find(ri); it != journal.rows().end()) {
      payload = it->second;
      ++out.resumed;
    } else {
      ScenarioConfig cfg = base;
      cfg.road.type = "iso";
      cfg.road.road_class = road;
      const TunedSet ts = tune_controller(cfg, t);
      YAML::Node n;
      n["objective"] = ts.tuning.evaluation.objective;
      n["feasible"] = ts.tuning.evaluation.feasible();
      n["status"] = ts.tuning.evaluation.status;
      double ho = 0, pa = 0;
      for (const auto& m : ts.held_out.runs) ho += m.rms_body_acc / static_cast<double>(ts.held_out.runs.size());
      for (double v : ts.passive_held_out) pa += v / static_cast<double>(ts.passive_held_out.size());
      n["held_out_rms_body_acc"] = ho;
      n["held_out_passive_rms_body_acc"] = pa;
      for (std::size_t i = 0; i < ts.keys.size(); ++i) n["gains"][ts.keys[i]] = ts.gains[i];
      YAML::Emitter em;
      em.SetDoublePrecision(12);
      em << YAML::Flow << n;
      payload = em.c_str();
      for (char& c : payload)
        if (c == '\n') c = ' ';
      journal.append(ri, payload);
    }
    const YAML::Node n = YAML::Load(payload);
    GainSet g;
    g.name = road;
    tab << road << ',' << t.seed << ',' << clean(n["status"].as<std::string>()) << ',' << n["objective"].as<double>()
        << ',' << (n["feasible"].as<bool>() ? "true" : "false") << ',' << n["held_out_rms_body_acc"].as<double>() << ','
        << n["held_out_passive_rms_body_acc"].as<double>();
    for (const auto& r : base.controller.gain_ranges()) {
      const double v = n["gains"][r.key].as<double>();
      g.gains.emplace_back(r.key, v);
      tab << ',' << v;
    }
    tab << '\n';
    if (!n["feasible"].as<bool>()) ++out.failed;
    db.sets.push_back(g);
    if (cx.opt.progress) cx.opt.progress(st.name, ++done, roads.size());
  }
  db.description = "tuned by study " + cx.spec.name + ", stage " + st.name;
  YAML::Node prov;
  prov["stage_hash"] = hash;
  prov["tune_seed"] = t.seed;
  prov["optimizer"] = t.optimizer;
  db.provenance = prov;
  const std::string dbf = cx.dir + "/" + st.name + ".yaml", table = cx.dir + "/" + st.name + ".csv";
  write_controller_database(dbf, db);
  write_file_atomically(table, [&](std::ostream& o) { o << tab.str(); });
  out.files = {table, dbf};
  write_sidecar(cx, st, table, hash, start, roads.size(), out.failed, base, out.files);
  journal.remove();
  return out;
}

StageOutcome run_fit(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  const std::string start = utc_now();
  ScenarioConfig base = stage_base(cx, st, "");
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, base, src);
  const SyntheticBenchOptions& b = st.bench;  // parsed and checked when the study was loaded
  const double factor = st.initial_factor;
  ActuatorFitOptions fo;
  fo.fit = st.fit_parameters;
  const BenchRecord rec = make_synthetic_bench(base.actuator, b);
  fo.initial = base.actuator;
  fo.initial.alpha *= factor;
  fo.initial.leakage /= factor;
  fo.initial.valve_width *= factor;
  const ActuatorFitResult r = fit_actuator(rec, fo);
  std::ostringstream tab;
  tab << std::setprecision(10) << "parameter,true,fitted,std_error,relative_error,status\n";
  for (const auto& p : r.parameters) {
    const double tv = p.name == "alpha" ? base.actuator.alpha : p.name == "C_tp" ? base.actuator.leakage
                                                                               : base.actuator.discharge_coefficient * base.actuator.valve_width;
    tab << p.name << ',' << tv << ',' << p.value << ',' << p.std_error << ',' << (p.value - tv) / tv << ',' << r.status << '\n';
  }
  if (r.status != "ok") out.failed = 1;
  const std::string table = cx.dir + "/" + st.name + ".csv", act = cx.dir + "/" + st.name + "_actuator.yaml";
  ScenarioConfig fitted;
  fitted.actuator = r.fitted;
  YAML::Node only;
  only["actuator"] = resolved_yaml(fitted)["actuator"];
  write_file_atomically(act, [&](std::ostream& o) { o << "# fitted by study " << cx.spec.name << "\n" << yaml_text(only) << "\n"; });
  write_file_atomically(table, [&](std::ostream& o) { o << tab.str(); });
  out.files = {table, act};
  write_sidecar(cx, st, table, hash, start, 1, out.failed, base, out.files);
  return out;
}

StageOutcome run_classifier(Context& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  out.cases = 1;
  const std::string start = utc_now();
  ClassifierTrainingConfig t = st.classifier;  // parsed and checked when the study was loaded
  t.base = stage_base(cx, st, "");
  ConfigSources src;
  for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, t.base, src);
  t.gains = read_controller_database(cx.dir + "/" + st.gains_from + ".yaml");
  t.threads = cx.opt.threads;
  ClassifierTrainingReport rep;
  ClassifierModel m = train_road_classifier(t, rep);
  YAML::Node prov;
  prov["stage_hash"] = hash;
  prov["classifier_seed"] = t.seed;
  for (const auto& [k, v] : rep.seeds) prov["road_seeds"][k] = v;
  m.provenance = prov;
  const std::string model = cx.dir + "/" + st.name + ".yaml", table = cx.dir + "/" + st.name + ".csv";
  save_classifier(model, m);
  std::ostringstream tab;
  tab << std::setprecision(6)
      << "dataset,outputs,rcc,irc,rin,precision,recall,f_score,macro_f1,f1_A,f1_B,f1_C,signal,bands,selected_features\n";
  std::string bands, feats;
  for (const auto& b : rep.bands) bands += (bands.empty() ? "" : " ") + b;
  for (const auto& f : rep.selected_features) feats += (feats.empty() ? "" : " ") + f;
  auto row = [&](const DatasetScore& d) {
    const auto& c = d.score;
    tab << d.name << ',' << d.truth.size() << ',' << c.rcc << ',' << c.irc << ',' << c.rin << ',' << c.precision << ','
        << c.recall << ',' << c.f_score << ',' << c.macro_f1;
    for (std::size_t k = 0; k < 3; ++k) tab << ',' << (k < c.class_f1.size() ? c.class_f1[k] : 0.0);
    tab << ',' << m.signal << ',' << bands << ',' << feats << '\n';
  };
  for (const auto& d : rep.tests) row(d);
  row(rep.validation);
  write_file_atomically(table, [&](std::ostream& o) { o << tab.str(); });
  std::ostringstream idx, roc;
  idx << std::setprecision(6) << "signal,road,node,f_lo_hz,f_hi_hz,theta,admissible_eq38,chosen\n";
  for (const auto& r : rep.index) {
    const bool chosen = r.signal == m.signal && std::find(rep.bands.begin(), rep.bands.end(), r.node) != rep.bands.end();
    idx << r.signal << ',' << r.road << ',' << r.node << ',' << r.f_lo << ',' << r.f_hi << ',' << r.theta << ','
        << (r.admissible ? "true" : "false") << ',' << (chosen ? "true" : "false") << '\n';
  }
  roc << "class,threshold,fpr,tpr\n";
  for (const auto& q : rep.roc)
    roc << m.class_names[static_cast<std::size_t>(q.cls)] << ',' << q.threshold << ',' << q.fpr << ',' << q.tpr << '\n';
  const std::string fi = cx.dir + "/" + st.name + "_fig6a.csv", fr = cx.dir + "/" + st.name + "_roc.csv";
  write_file_atomically(fi, [&](std::ostream& o) { o << idx.str(); });
  write_file_atomically(fr, [&](std::ostream& o) { o << roc.str(); });
  out.files = {table, model, fi, fr};
  write_sidecar(cx, st, table, hash, start, 1, 0, t.base, out.files);  // last: the stage is complete
  return out;
}

}  // namespace

std::string simulate_table_header(const StudyStage& st) {
  std::string h = "case,replicate,seed,status";
  for (const auto& p : st.swept_paths()) h += "," + p;
  return h + "," + kMetricColumns + ",message";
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
    if (st.kind == "paper-tables") {
      StageOutcome r = outcome_of(st);
      r.files = write_paper_tables(cx.dir, st.t4_replicates, st.t5_replicates);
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
      out.stages.push_back(r);
      continue;
    }
    StageOutcome r = st.kind == "simulate"           ? run_simulate(cx, st, hash)
                     : st.kind == "tune"             ? run_tune(cx, st, hash)
                     : st.kind == "train-classifier" ? run_classifier(cx, st, hash)
                                                     : run_fit(cx, st, hash);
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
    if (st.kind == "simulate") {
      const auto n = expand_cases(s, st).size();
      sims += n;
      os << ": " << n << " cases (" << st.replicates << " replicates each)";
      const auto sw = st.swept_paths();
      if (!sw.empty()) {
        os << ", sweeping";
        for (const auto& p : sw) os << ' ' << p;
      }
    } else if (st.kind == "tune") {
      const std::size_t roads = st.tune_roads.size();
      const long sw = st.tune.pso.swarm, it = st.tune.pso.iterations, re = st.tune.realisations;
      const std::size_t n = roads * static_cast<std::size_t>(sw * it * re);
      sims += n;
      os << ": " << roads << " road classes, " << n << " simulations";
    } else if (st.kind == "train-classifier") {
      os << ": insensitive index, training, testing and validation runs";
    } else {
      os << ": 1 fit";
    }
    os << "\n";
  }
  os << "  about " << sims << " closed-loop simulations in all\n";
  return os.str();
}

}  // namespace raisc
