#include "studies/workflow/paper_tables.hpp"

#include <algorithm>
#include <stdexcept>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/classify/classification_score.hpp"
#include "core/config/config_error.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
#include "core/road/iso8608.hpp"
#include "core/stats/sample_summary.hpp"
#include "optimize/tuning/chance_constraint.hpp"
#include "studies/workflow/paper_reference.hpp"

namespace raisc {

namespace {

/// A stage's table; a missing one names the stage that should have written it.
TextCsv read(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError("paper tables: missing " + path + " (did its stage run?)");
  return read_text_csv(path);
}

const char* kRoads[] = {"A", "B", "C", "All"};


/// Eq (43) per replicate, rows first .. first + R - 1 of a design's table
/// against the passive table's same rows (same roads): mean and CI of the
/// decrease over the ok runs, and whether every run was ok and met the
/// constraints.
struct Decrease {
  SampleSummary summary;
  bool ok = true;
};
Decrease decrease_of(const TextCsv& t, const TextCsv& passive, std::size_t first, int R) {
  std::vector<double> dec;
  bool ok = true;
  for (int r = 0; r < R; ++r) {
    const std::size_t i = first + static_cast<std::size_t>(r);
    if (t.text(i, "status") != "ok") {
      ok = false;
      continue;
    }
    dec.push_back(100.0 * (1.0 - t.number(i, "rms_body_acc_m_s2") / passive.number(i, "rms_body_acc_m_s2")));
    ok = ok && t.text(i, "constraints_ok") == "true";
  }
  return {summarize(dec), ok};
}

}  // namespace

void PaperTablesOptions::describe(FieldRegistry& r) {
  r.integer("t4_replicates", t4_replicates, "-", "replicates per road of the t4_* stages");
  r.integer("t5_replicates", t5_replicates, "-", "replicates per road and condition of the t5* stages");
  r.integer("t4r_replicates", t4r_replicates, "-", "fresh roads per class of the t4r_* stages (the robust Table 4)");
}

std::string PaperTablesOptions::validate() const {
  for (int v : {t4_replicates, t5_replicates, t4r_replicates})
    if (v < 1 || v > 1000) return "must lie in [1, 1000]";
  return {};
}

const std::vector<std::pair<std::string, std::string>>& paper_tables_inputs() {
  static const std::vector<std::pair<std::string, std::string>> v = {
      {"tune_hosm", "tune"},          {"classifier_lambda_1", "train-classifier"},
      {"classifier_lambda_0_5", "train-classifier"}, {"classifier_lambda_2", "train-classifier"},
      {"classifier_lambda_5", "train-classifier"},   {"classifier_cs2", "train-classifier"},
      {"classifier_cs3", "train-classifier"},        {"t4_passive", "simulate"},
      {"t4_ann", "simulate"},         {"t4_ihosm", "simulate"},
      {"t4_skyhook", "simulate"},     {"t4_lqr", "simulate"},
      {"t4_raisc", "simulate"},       {"t5_passive", "simulate"},
      {"t5_raisc", "simulate"},       {"tune_hosm_kalman", "tune"},
      {"t5n_passive", "simulate"},    {"t5n_raisc_kalman", "simulate"},
      {"t5n_raisc_kalman_tuned", "simulate"},
      {"classifier_iso_psd", "train-classifier"}, {"t4_raisc_iso_psd", "simulate"},
      {"tune_hosm_robust", "tune"},   {"t4r_passive", "simulate"},
      {"t4r_raisc", "simulate"},      {"t4r_raisc_paper_gains", "simulate"},
      {"t5n_raisc_kalman_robust", "simulate"}};
  return v;
}

namespace {

/// Writes one of the study's tables (its file name, its text) and lists it.
using Emit = std::function<void(const std::string& name, const std::string& text)>;

/// Table 2.
void table2(const std::string& dir, const Emit& emit) {
  const TextCsv t = read(dir + "/tune_hosm.csv");
  std::ostringstream os;
  os << std::setprecision(6) << "road,parameter,range_lo,range_hi,ours,paper\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (const auto& g : HosmParams::gain_ranges())
      os << t.text(r, "road") << ',' << g.key << ',' << g.lo << ',' << g.hi << ',' << t.number(r, g.key) << ','
         << paper_text({"table2", t.text(r, "road"), g.key}) << '\n';
  emit("table2.csv", os.str());
}

/// Table 4: per replicate against passive on the same roads (common seeds).
void table4(const std::string& dir, int R4, const Emit& emit) {
  const TextCsv passive = read(dir + "/t4_passive.csv");
  std::ostringstream os;
  os << std::setprecision(6)
     << "controller,road,replicates,rms_body_acc_m_s2,rms_body_acc_m_s2_ci95,decrease_pct,decrease_pct_ci95,"
        "max_abs_stroke_m,max_abs_force_N,max_tire_load_ratio,constraints_ok,paper_rms_body_acc_m_s2,paper_decrease_pct\n";
  for (const char* ctrl : {"passive", "ann", "ihosm", "raisc", "skyhook", "lqr", "raisc_iso_psd"}) {
    const TextCsv t = read(dir + "/t4_" + std::string(ctrl) + ".csv");
    for (int g = 0; g < 4; ++g) {
      std::vector<double> rms, dec;
      double stroke = 0, force = 0, sc = 0;
      bool ok = true;
      for (int r = 0; r < R4; ++r) {
        const std::size_t i = static_cast<std::size_t>(g * R4 + r);
        if (t.text(i, "status") != "ok") {
          ok = false;
          continue;
        }
        const double a = t.number(i, "rms_body_acc_m_s2"), p = passive.number(i, "rms_body_acc_m_s2");
        rms.push_back(a);
        dec.push_back(100.0 * (1.0 - a / p));
        stroke = std::max(stroke, t.number(i, "max_abs_stroke_m"));
        force = std::max(force, t.number(i, "max_abs_force_N"));
        sc = std::max(sc, t.number(i, "max_tire_load_ratio"));
        ok = ok && t.text(i, "constraints_ok") == "true";
      }
      const auto s = summarize(rms), d = summarize(dec);
      const std::string road = kRoads[g];
      os << ctrl << ',' << road << ',' << s.n << ',' << csv_number(s.mean, 6) << ',' << csv_number(s.ci95_half, 6) << ',' << csv_number(d.mean, 6) << ','
         << csv_number(d.ci95_half, 6) << ',' << stroke << ',' << force << ',' << sc << ',' << (ok ? "true" : "false") << ','
         << paper_text({"table4", ctrl, road}) << ',' << paper_text({"table4", "decrease_pct", ctrl, road}) << '\n';
    }
  }
  emit("table4.csv", os.str());
}

/// Table 5: RAISC against passive under the same perturbed plant and roads.
void table5(const std::string& dir, int R5, const Emit& emit) {
  const TextCsv t = read(dir + "/t5_raisc.csv"), p = read(dir + "/t5_passive.csv");
  const std::vector<std::pair<std::string, std::string>> conds = {
      {"m_b", "5"},          {"m_b", "7.5"},         {"k_s", "10"},          {"k_s", "20"},
      {"c_p", "10"},         {"c_p", "20"},          {"beta_e_C_tp", "5"},   {"beta_e_C_tp", "7.5"},
      {"stroke_noise", "2.5e-3"}, {"stroke_noise", "5e-3"}};
  std::ostringstream os;
  os << std::setprecision(6)
     << "type,parameter,uncertainty,road,replicates,decrease_pct,decrease_pct_ci95,constraints_ok,paper_decrease_pct\n";
  const int nc = static_cast<int>(conds.size());
  for (int road = 0; road < 3; ++road)
    for (int c = 0; c < nc; ++c) {
      const auto [d, ok] = decrease_of(t, p, static_cast<std::size_t>((road * nc + c) * R5), R5);
      const auto& [param, unc] = conds[static_cast<std::size_t>(c)];
      const std::string key = param + "_" + unc;
      os << (param == "stroke_noise" ? "sensor noise" : "uncertainty") << ',' << param << ','
         << (param == "stroke_noise" ? unc + " m" : unc + " %") << ',' << kRoads[road] << ',' << d.n << ',' << csv_number(d.mean, 6)
         << ',' << csv_number(d.ci95_half, 6) << ',' << (ok ? "true" : "false") << ',' << paper_text({"table5", key, kRoads[road]})
         << '\n';
    }
  // The noise rows through the Kalman estimator (realistic sensor suite),
  // appended so that the rows above keep their place.
  for (const auto& [stage, param] : std::vector<std::pair<std::string, std::string>>{
           {"t5n_raisc_kalman", "stroke_noise_kalman"},
           {"t5n_raisc_kalman_tuned", "stroke_noise_kalman_tuned"},
           {"t5n_raisc_kalman_robust", "stroke_noise_kalman_robust"}}) {
    const TextCsv k = read(dir + "/" + stage + ".csv"), kp = read(dir + "/t5n_passive.csv");
    const char* noise[] = {"2.5e-3", "5e-3"};
    for (int road = 0; road < 3; ++road)
      for (int c = 0; c < 2; ++c) {
        const auto [d, ok] = decrease_of(k, kp, static_cast<std::size_t>((road * 2 + c) * R5), R5);
        os << "sensor noise," << param << ',' << noise[c] << " m," << kRoads[road] << ',' << d.n << ',' << csv_number(d.mean, 6) << ','
           << csv_number(d.ci95_half, 6) << ',' << (ok ? "true" : "false") << ','
           << paper_text({"table5", std::string("stroke_noise_") + noise[c], kRoads[road]}) << '\n';
      }
  }
  emit("table5.csv", os.str());
}

/// Classifier: testing and validation of the classifier stage, and the
/// online validation of RAISC on the A-B-C run (its trace).
void classifier_table(const std::string& dir, int R4, std::vector<std::string>& files, const Emit& emit) {
  std::ostringstream os;
  os << std::setprecision(6) << "dataset,method,f_score,macro_f1,paper_f_score,note\n";
  for (const auto& [stage, method] : {std::pair<std::string, std::string>{"classifier_lambda_1", "pnn"},
                                      {"classifier_iso_psd", "iso_psd"}}) {
    const TextCsv c = read(dir + "/" + stage + ".csv");
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      const std::string d = c.text(r, "dataset");
      if (d == "all")
        os << "testing," << method << ',' << c.text(r, "f_score") << ',' << c.text(r, "macro_f1") << ','
           << paper_text({"classifier", "f_score_testing"}) << ",nine road-controller pairs\n";
      if (d == "validation")
        os << "validation_fixed_controller_B," << method << ',' << c.text(r, "f_score") << ',' << c.text(r, "macro_f1")
           << ",,A-B-C with controller B\n";
    }
  }
  // Online: the gain set in use against the true class at every 0.5 s.
  for (const auto& [stage, method] : {std::pair<std::string, std::string>{"t4_raisc", "pnn"},
                                      {"t4_raisc_iso_psd", "iso_psd"}}) {
    const TextCsv tr = read(dir + "/" + stage + "_trace.csv");
    std::vector<int> truth, pred;
    const std::string all_case = std::to_string(3 * R4);
    double next = 0.5;
    for (std::size_t r = 0; r < tr.rows.size(); ++r) {
      if (tr.text(r, "case") != all_case) continue;
      const double t = tr.number(r, "t_s");
      if (t + 1e-9 < next) continue;
      next += 0.5;
      truth.push_back(RoadClass::of(tr.text(r, "true_class")).index());
      pred.push_back(t < 1.0 - 1e-9 ? -1 : static_cast<int>(tr.number(r, "controller_mode")));
    }
    const auto s = score_classification(truth, pred, 3);
    os << "validation_online_raisc," << method << ',' << s.f_score << ',' << s.macro_f1 << ','
       << paper_text({"classifier", "f_score_validation"}) << ",A-B-C run of RAISC: gain set in use vs true class\n";
  }
  emit("classifier.csv", os.str());
  std::filesystem::copy_file(dir + "/classifier_lambda_1_fig6a.csv", dir + "/fig6a_insensitive_index.csv",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(dir + "/classifier_lambda_1_roc.csv", dir + "/fig6b_roc.csv",
                             std::filesystem::copy_options::overwrite_existing);
  files.push_back(dir + "/fig6a_insensitive_index.csv");
  files.push_back(dir + "/fig6b_roc.csv");
}

/// Fig 9a and 9b.
void fig9(const std::string& dir, const Emit& emit) {
  std::ostringstream a;
  a << std::setprecision(6) << "lambda_s,f_score_testing,f_score_validation,paper_f_score\n";
  for (const auto& [lam, stage] : std::vector<std::pair<std::string, std::string>>{
           {"0.5", "classifier_lambda_0_5"}, {"1", "classifier_lambda_1"}, {"2", "classifier_lambda_2"}, {"5", "classifier_lambda_5"}}) {
    const TextCsv c = read(dir + "/" + stage + ".csv");
    std::string test, val;
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      if (c.text(r, "dataset") == "all") test = c.text(r, "f_score");
      if (c.text(r, "dataset") == "validation") val = c.text(r, "f_score");
    }
    a << lam << ',' << test << ',' << val << ',' << (lam == "1" ? paper_text({"classifier", "f_score_interval_1s"}) : "")
      << '\n';
  }
  emit("fig9a_interval.csv", a.str());
  std::ostringstream b;
  b << std::setprecision(6) << "feature_case,road,f1,f_score_all,selected_features\n";
  for (const auto& [cs, stage] : std::vector<std::pair<std::string, std::string>>{
           {"Cs-1", "classifier_lambda_1"}, {"Cs-2", "classifier_cs2"}, {"Cs-3", "classifier_cs3"}}) {
    const TextCsv c = read(dir + "/" + stage + ".csv");
    for (std::size_t r = 0; r < c.rows.size(); ++r)
      if (c.text(r, "dataset") == "all")
        for (const char* k : {"A", "B", "C"})
          b << cs << ',' << k << ',' << c.text(r, std::string("f1_") + k) << ',' << c.text(r, "f_score") << ','
            << c.text(r, "selected_features") << '\n';
  }
  emit("fig9b_features.csv", b.str());
}

/// Fig 10 and Fig 7-8.
void fig10_and_traces(const std::string& dir, int R4, const Emit& emit) {
  std::ostringstream os;
  os << "controller,road,frequency_hz,psd_m2_s4_per_hz\n";
  for (const char* ctrl : {"passive", "ann", "ihosm", "raisc", "skyhook", "lqr", "raisc_iso_psd"}) {
    const TextCsv t = read(dir + "/t4_" + std::string(ctrl) + "_psd.csv");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const int g = std::stoi(t.text(r, "case")) / R4;
      os << ctrl << ',' << kRoads[g] << ',' << t.text(r, "frequency_hz") << ',' << t.text(r, "psd_m2_s4_per_hz") << '\n';
    }
  }
  emit("fig10_psd.csv", os.str());
  const TextCsv tr = read(dir + "/t4_raisc_trace.csv");
  std::ostringstream ts;
  ts << "t_s,road_m,true_class,estimated_class,body_acc_m_s2,stroke_m,force_N,tire_load_ratio\n";
  const std::string all_case = std::to_string(3 * R4);
  for (std::size_t r = 0; r < tr.rows.size(); ++r) {
    if (tr.text(r, "case") != all_case) continue;
    const int mode = static_cast<int>(tr.number(r, "controller_mode"));
    ts << tr.text(r, "t_s") << ',' << tr.text(r, "road_m") << ',' << tr.text(r, "true_class") << ','
       << RoadClass::from_index(mode).letter() << ',' << tr.text(r, "body_acc_m_s2") << ',' << tr.text(r, "stroke_m") << ','
       << tr.text(r, "force_N") << ',' << tr.text(r, "tire_load_ratio") << '\n';
  }
  emit("fig7_8_traces.csv", ts.str());
}

/// The robust Table 4: RAISC with gains tuned over 10 roads per class
/// (tune_hosm_robust) and with the paper's one-road gains (tune_hosm), on
/// R4r fresh roads per class shared with the passive car: the decrease, how
/// many roads break a limit (with the Clopper-Pearson 95 % bound) and on how
/// many RAISC's largest S_c exceeds the passive car's on the same road.
void table4_robust(const std::string& dir, int R4r, const Emit& emit) {
  const TextCsv passive = read(dir + "/t4r_passive.csv");
  std::ostringstream os;
  os << std::setprecision(6)
     << "gains,road,roads,rms_body_acc_m_s2,rms_body_acc_m_s2_ci95,passive_rms_body_acc_m_s2,decrease_pct,"
        "decrease_pct_ci95,violation_roads,violation_fraction,violation_upper95,sc_above_passive_roads,"
        "max_tire_load_ratio,passive_max_tire_load_ratio,max_abs_stroke_m,max_abs_force_N,paper_decrease_pct\n";
  for (const auto& [gains, stage] : std::vector<std::pair<std::string, std::string>>{
           {"robust", "t4r_raisc"}, {"paper", "t4r_raisc_paper_gains"}}) {
    const TextCsv t = read(dir + "/" + stage + ".csv");
    for (int g = 0; g < 3; ++g) {
      std::vector<double> rms, prms, dec;
      int violated = 0, above = 0;
      double sc = 0, psc = 0, stroke = 0, force = 0;
      for (int r = 0; r < R4r; ++r) {
        const std::size_t i = static_cast<std::size_t>(g * R4r + r);
        const double p = passive.number(i, "rms_body_acc_m_s2"), ps = passive.number(i, "max_tire_load_ratio");
        prms.push_back(p);
        psc = std::max(psc, ps);
        if (t.text(i, "status") != "ok") {  // a failed run breaks the limits and is worse than passive
          ++violated;
          ++above;
          continue;
        }
        const double a = t.number(i, "rms_body_acc_m_s2"), s = t.number(i, "max_tire_load_ratio");
        rms.push_back(a);
        dec.push_back(100.0 * (1.0 - a / p));
        if (t.text(i, "constraints_ok") != "true") ++violated;
        if (s > ps) ++above;
        sc = std::max(sc, s);
        stroke = std::max(stroke, t.number(i, "max_abs_stroke_m"));
        force = std::max(force, t.number(i, "max_abs_force_N"));
      }
      const auto s = summarize(rms), ps = summarize(prms), d = summarize(dec);
      const std::string road = kRoads[g];
      os << gains << ',' << road << ',' << R4r << ',' << csv_number(s.mean, 6) << ',' << csv_number(s.ci95_half, 6) << ','
         << csv_number(ps.mean, 6) << ',' << csv_number(d.mean, 6) << ',' << csv_number(d.ci95_half, 6) << ',' << violated
         << ',' << csv_number(static_cast<double>(violated) / R4r, 6) << ','
         << csv_number(violation_upper_bound(violated, R4r), 6) << ',' << above << ',' << sc << ',' << psc << ','
         << stroke << ',' << force << ',' << paper_text({"table4", "decrease_pct", "raisc", road}) << '\n';
    }
  }
  emit("table4_robust.csv", os.str());
}

}  // namespace

const std::vector<std::string>& paper_table_files() {
  static const std::vector<std::string> v = {"table2.csv",          "table4.csv",        "table5.csv",
                                             "classifier.csv",      "fig6a_insensitive_index.csv", "fig6b_roc.csv",
                                             "fig9a_interval.csv",  "fig9b_features.csv", "fig10_psd.csv",
                                             "fig7_8_traces.csv",   "table4_robust.csv"};
  return v;
}

std::vector<std::string> write_paper_tables(const std::string& dir, const PaperTablesOptions& o) {
  std::vector<std::string> files;
  const Emit emit = [&](const std::string& name, const std::string& text) {
    const auto& own = paper_table_files();
    if (std::find(own.begin(), own.end(), name) == own.end())
      throw std::logic_error("paper tables: " + name + " is not in paper_table_files()");
    const std::string p = dir + "/" + name;
    write_file_atomically(p, [&](std::ostream& os) { os << text; });
    files.push_back(p);
  };
  table2(dir, emit);
  table4(dir, o.t4_replicates, emit);
  table5(dir, o.t5_replicates, emit);
  classifier_table(dir, o.t4_replicates, files, emit);
  fig9(dir, emit);
  fig10_and_traces(dir, o.t4_replicates, emit);
  table4_robust(dir, o.t4r_replicates, emit);
  return files;
}

}  // namespace raisc
