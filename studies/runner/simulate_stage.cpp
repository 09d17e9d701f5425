// The simulate stage kind: one closed-loop run per case, in parallel, each
// journalled; the table, PSD, trace and summary files; eq (43) against a
// compare_to stage.
#include "studies/runner/stage_context.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
#include "core/io/run_environment.hpp"
#include "core/parallel/bytes.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/stats/sample_summary.hpp"
#include "studies/runner/stage_journal.hpp"
#include "studies/workflow/simulate_workflow.hpp"

namespace raisc {

namespace fs = std::filesystem;

namespace {

/// The road class a case runs on: the last of the study base's, the stage's
/// `set` and the case's swept values that names road.class (the order
/// case_config applies them), without building the case's configuration.
std::string case_road_class(const StudySpec& spec, const StudyStage& st, const StudyCase& c) {
  std::string rc = spec.base.road.road_class;
  for (const auto& [k, v] : st.set)
    if (k == "road.class" && v.IsScalar()) rc = v.Scalar();
  for (const auto& [k, v] : c.assignments)
    if (k == "road.class" && v.IsScalar()) rc = v.Scalar();
  return rc;
}

/// Eq (43) per case against the same case of the reference stage
/// (st.compare_to, same road): a column before each row's message; empty
/// when either run failed.
void add_decrease_column(const std::string& dir, const StudyStage& st, std::map<std::size_t, std::string>& rows) {
  const TextCsv reference = read_text_csv(dir + "/" + st.compare_to + ".csv");
  std::map<std::size_t, double> ref;
  for (std::size_t r = 0; r < reference.rows.size(); ++r) {
    double v, c;
    if (reference.text(r, "status") == "ok" && parse_csv_number(reference.text(r, "case"), c) &&
        parse_csv_number(reference.text(r, "rms_body_acc_m_s2"), v) && v > 0)
      ref[static_cast<std::size_t>(c)] = v;
  }
  const std::size_t ours = 4 + st.swept_paths().size();
  for (auto& [i, r] : rows) {
    const auto f = split_csv_line(r);
    double a;
    CsvRow d(9);
    if (f.size() > ours && f[3] == "ok" && ref.count(i) && parse_csv_number(f[ours], a)) d << 100.0 * (1.0 - a / ref[i]);
    else d.blank();
    const auto last = r.rfind(',');
    r = r.substr(0, last) + "," + d.str() + r.substr(last);
  }
}

/// The summary table: per group of cases (the same values of the grouping
/// paths, every swept path unless group_by says, in order of first
/// appearance), the mean and 95 % CI of each summarised metric over its ok rows.
std::string summary_text(const StudyStage& st, const std::vector<StudyCase>& cases,
                         const std::map<std::size_t, std::string>& rows, VehicleLayout layout) {
  // Groups: the cases with the same values of the grouping paths (every
  // swept path unless group_by says), in order of first appearance.
  const std::vector<std::string> keys = st.group_by ? *st.group_by : st.swept_paths();
  std::vector<std::pair<std::vector<std::string>, std::vector<std::size_t>>> groups;
  for (const auto& c : cases) {
    std::vector<std::string> key;
    for (const auto& k : keys)
      for (const auto& [path, v] : c.assignments)
        if (path == k) key.push_back(value_text(v));
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
    if (it == groups.end()) groups.push_back({key, {c.index}});
    else it->second.push_back(c.index);
  }
  std::ostringstream su;
  su << "group";
  for (const auto& p : keys) su << ',' << column_name(p);
  su << ",cases,ok";
  const auto& names = summary_metrics(layout);
  for (const auto& m : names) su << ',' << m << "_mean," << m << "_ci95";
  su << '\n';
  // The summarised metrics' places in a row: after case, replicate, seed,
  // status and the swept values, in metric_columns(layout) order.
  const std::size_t m0 = 4 + st.swept_paths().size();
  std::vector<std::size_t> idx;
  for (const auto& name : names)
    for (std::size_t k = 0; k < metric_columns(layout).size(); ++k)
      if (name == metric_columns(layout)[k].name) idx.push_back(m0 + k);
  const std::size_t nm = idx.size(), last = idx.empty() ? m0 : *std::max_element(idx.begin(), idx.end());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::vector<double>> cols(nm);
    int ok = 0;
    for (std::size_t i : groups[g].second) {
      const std::vector<std::string> f = split_csv_line(rows.at(i));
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
    for (const auto& v : groups[g].first) su << ',' << v;
    su << ',' << groups[g].second.size() << ',' << ok;
    for (const auto& c : cols) {
      const auto s = summarize(c);
      su << ',' << csv_number(s.mean, 9) << ',' << csv_number(s.ci95_half, 9);
    }
    su << '\n';
  }
  return su.str();
}

}  // namespace

StageOutcome run_simulate(StageContext& cx, const StudyStage& st, const std::string& hash) {
  StageOutcome out = outcome_of(st);
  const std::string table = cx.dir + "/" + st.name + ".csv";
  const std::string start = utc_now();
  const auto cases = expand_cases(cx.spec, st);
  out.cases = cases.size();
  const StageInputs inputs = load_stage_inputs(cx, st);
  std::optional<StageJournal> journal;  // the root's
  std::map<std::size_t, std::string> rows = open_stage_journal(cx, st, hash, cases.size(), journal);
  out.resumed = rows.size();
  std::vector<std::size_t> todo;
  for (const auto& c : cases)
    if (!rows.count(c.index)) todo.push_back(c.index);
  if (cx.ranks.root() && cx.ranks.distributed() && todo.size() < static_cast<std::size_t>(cx.ranks.size()))
    std::cerr << "raisc run: stage " << st.name << ": " << todo.size() << " cases to run on " << cx.ranks.size()
              << " MPI ranks: " << cx.ranks.size() - static_cast<int>(todo.size()) << " of them will have nothing to do\n";
  std::size_t done = out.resumed;
  if (cx.opt.progress) cx.opt.progress(st.name, done, cases.size());  // the stage starts: its clock starts
  std::vector<std::string> new_rows(cases.size());
  std::vector<std::string> extras(cases.size());
  // The stage's vehicle layout (its base and set; a sweep cannot change it)
  // names its table's columns.
  const VehicleLayout layout = [&] {
    ScenarioConfig cfg = stage_base(cx, st, inputs, "");
    ConfigSources src;
    for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, cfg, src);
    return cfg.vehicle.layout;
  }();
  const int threads = cx.opt.threads > 0 ? cx.opt.threads : omp_get_max_threads();
  // One case: its table row, and the PSD / trace lines of a replicate-0 case.
  auto run_case = [&](const StudyCase& c, std::string& row_text, std::string& extra_text) {
    std::ostringstream row;
    row << std::setprecision(9) << c.index << ',' << c.replicate << ',' << seed_text(c.seed) << ',';
    std::string status, message, metrics;
    try {
      // The gain set follows the case's road class: read from the values
      // that set it, then the case is built on the stage base with the gains.
      std::string road_class;
      if (!st.database(cx.dir).empty()) road_class = case_road_class(cx.spec, st, c);
      ScenarioConfig cfg = stage_base(cx, st, inputs, road_class);
      ConfigSources src;
      for (const auto& [k, v] : st.set) apply_value(k, v, {cx.spec.file, 0, 0}, cfg, src);
      // design: nominal: the controller is designed on the stage's plant, before the case's values.
      std::optional<DesignModel> design;
      if (st.design_nominal) design = DesignModel{cfg.vehicle, cfg.actuator};
      for (const auto& [k, v] : c.assignments) apply_value(k, v, {cx.spec.file, 0, 0}, cfg, src);
      cfg.simulation.seed = c.seed;
      // Replicate 0 reports its PSD and trace (the stage's extra files).
      const bool extra = c.replicate == 0 && (st.psd || st.trace);
      const SimulatedRun sim = simulate_run(cfg, design, {extra && st.trace, extra && st.psd, extra ? 400.0 : 0.0});
      const ScenarioRun& r = sim.run;
      if (extra) {
        std::ostringstream ex;
        ex << std::setprecision(7);
        for (const PsdPoint& p : sim.psd) ex << "psd," << c.index << ',' << p.frequency_hz << ',' << p.density << '\n';
        if (st.trace) sim.trace.write_rows(ex, "trace," + std::to_string(c.index) + ",", 7);
        extra_text = ex.str();
      }
      metrics = metric_columns_row(r.result.metrics, layout);
      status = to_string(r.result.status);
      message = r.result.message;
    } catch (const ConfigError& e) {
      status = to_string(SimStatus::invalid);
      message = e.what();
      metrics = metric_columns_blank(layout);
    } catch (const std::exception& e) {
      // Not the input's fault: still a row with a status, never a crash.
      status = to_string(SimStatus::error);
      message = e.what();
      metrics = metric_columns_blank(layout);
    }
    row << status;
    for (const auto& [k, v] : c.assignments) row << ',' << value_text(v);
    row << ',' << metrics << ',' << csv_field(message);
    row_text = row.str();
  };
  // The cases over every rank's threads (core/parallel/task_pool.hpp); the
  // root journals each row as it arrives. A failed journal write stops the
  // hand-out and is rethrown after the loop.
  cx.load.merge(run_tasks(
      cx.ranks, todo.size(), threads,
      [&](std::size_t t) {
        std::string row, extra;
        run_case(cases[todo[t]], row, extra);
        return ByteWriter().put_text(row).put_text(extra).take();
      },
      [&](std::size_t t, const std::string& bytes) {
        const std::size_t i = todo[t];
        ByteReader r(bytes);
        new_rows[i] = r.get_text();
        extras[i] = r.get_text();
        journal->append(i, new_rows[i]);
        ++done;
        if (cx.opt.progress) cx.opt.progress(st.name, done, cases.size());
      }));
  if (!cx.ranks.root()) return out;  // the root writes the stage's files
  for (std::size_t i : todo) rows[i] = new_rows[i];
  if (!st.compare_to.empty()) add_decrease_column(cx.dir, st, rows);
  std::ostringstream tab;
  tab << simulate_table_header(st, layout) << '\n';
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
    Trace of_layout;
    of_layout.layout = layout;
    ts << "case," << of_layout.csv_header() << '\n';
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
    const std::string su = summary_text(st, cases, rows, layout);
    const std::string sp = cx.dir + "/" + st.name + "_summary.csv";
    write_file_atomically(sp, [&](std::ostream& o) { o << su; });
    write_sidecar(cx, st, sp, hash, start, cases.size(), out.failed, stage_base(cx, st, inputs, ""));
    out.files.push_back(sp);
  }
  write_sidecar(cx, st, table, hash, start, cases.size(), out.failed, stage_base(cx, st, inputs, ""), out.files);
  journal->remove();
  return out;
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

std::string simulate_table_header(const StudyStage& st, VehicleLayout layout) {
  std::string h = "case,replicate,seed,status";
  for (const auto& p : st.swept_paths()) h += "," + column_name(p);
  h += "," + metric_columns_header(layout);
  if (!st.compare_to.empty()) h += ",rms_body_acc_decrease_pct";
  return h + ",message";
}

}  // namespace raisc
