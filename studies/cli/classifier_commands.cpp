// raisc train-classifier, classify, features: the road classifier of
// Sect 3.3 (insensitive bands, wavelet-packet features, mRMR, PNN).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/classify/classifier_training.hpp"
#include "core/classify/frame_features.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/paper_reference.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"

namespace raisc::cli {

namespace {

struct TrainOptions {
  ScenarioOptions scenario;
  ClassifierTrainingConfig t;
  std::string gains = RAISC_SOURCE_DIR "/studies/gains/paper_table2.yaml";
  std::string out = "classifier.yaml";
  std::string report_dir;
};

/// A recorded signal: two columns, time [s] and acceleration [m/s^2].
struct Recorded {
  std::vector<double> t, x;
  double rate = 0;
};

Recorded read_signal_csv(const std::string& path, double min_rate, int min_samples) {
  const NumericCsv csv = read_numeric_csv(path);
  if (csv.columns.size() != 2)
    throw ConfigError(path + ": " + std::to_string(csv.columns.size()) +
                      " columns, expected 2 (time in s, acceleration in m/s^2)");
  Recorded r{csv.columns[0], csv.columns[1], 0};
  if (r.t.size() < 2) throw ConfigError(path + ": needs at least 2 samples");
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (!(r.t[i] > r.t[i - 1]))
      throw ConfigError(path + ":" + std::to_string(csv.line_of_row[i]) + ": time must be strictly increasing");
  const double dt = (r.t.back() - r.t.front()) / static_cast<double>(r.t.size() - 1);
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (std::abs((r.t[i] - r.t[i - 1]) - dt) > 0.01 * dt)
      throw ConfigError(path + ":" + std::to_string(csv.line_of_row[i]) + ": sample spacing " +
                        std::to_string(r.t[i] - r.t[i - 1]) + " s differs from the mean " + std::to_string(dt) +
                        " s by more than 1 %: the signal must be uniformly sampled");
  r.rate = 1.0 / dt;
  if (r.rate < min_rate * (1 - 1e-6))
    throw ConfigError(path + ": sampled at " + std::to_string(r.rate) + " Hz, below the classifier's " +
                      std::to_string(min_rate) + " Hz");
  const double seconds = r.t.back() - r.t.front();
  if (static_cast<int>(seconds * min_rate) + 1 < min_samples)
    throw ConfigError(path + ": " + std::to_string(seconds) + " s of signal is shorter than one frame");
  return r;
}

std::string fmt_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

void add_train_classifier(CLI::App& app, int& /*exit_code*/) {
  auto opt = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train-classifier",
      "Build the road classifier (Sect 3.3, Table 3): insensitive index of wheel and body\n"
      "acceleration under controller sets C_A, C_B, C_C (eq 36-39), the three insensitive packet\n"
      "bands, 12 features (Table 1), mRMR selection, a PNN with sigma by cross-validation; then\n"
      "the testing set (nine road-controller pairs) and the A-B-C validation run.");
  opt->scenario.add_to(*cmd);
  cmd->add_option("--controller-db", opt->gains, "controller database with sets A, B, C (default the paper's Table 2)");
  cmd->add_option("--out", opt->out, "classifier model YAML (default classifier.yaml)");
  cmd->add_option("--report-dir", opt->report_dir,
                  "write fig6a_insensitive_index.csv, classifier_scores.csv, fig6b_roc.csv, confusion.csv, "
                  "validation_frames.csv here");
  cmd->add_option("--frame", opt->t.model.frame, "classification interval lambda [s] (default 1)");
  cmd->add_option("--overlap", opt->t.model.overlap, "frame overlap fraction (default 0.5)");
  cmd->add_option("--rate", opt->t.model.rate, "classifier sample rate [Hz] (default 200)");
  cmd->add_option("--cutoff", opt->t.model.cutoff, "anti-alias cut-off [Hz] (default 50)");
  cmd->add_option("--wavelet", opt->t.model.wavelet, "haar, db2, db4 (default), sym4");
  cmd->add_option("--features", opt->t.feature_count, "features selected by mRMR (default 4)");
  cmd->add_option("--feature-case", opt->t.feature_case, "insensitive (Cs-1, default), all (Cs-2), time (Cs-3)");
  cmd->add_option("--signal", opt->t.force_signal, "force the measured signal (wheel_acc or body_acc)")
      ->check(CLI::IsMember({"wheel_acc", "body_acc"}));
  cmd->add_option("--train-duration", opt->t.train_duration, "training record per class [s] (default 150)");
  cmd->add_option("--test-duration", opt->t.test_duration, "testing record per pair [s] (default 100)");
  cmd->add_option("--classifier-seed", opt->t.seed, "seed of every road realisation (default 1)");
  cmd->add_option("--threads", opt->t.threads, "OpenMP threads (default all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->callback([opt] {
    ConfigSources src;
    ScenarioOptions so = opt->scenario;
    if (so.controller.empty()) so.controller = "hosm";
    ClassifierTrainingConfig t = opt->t;
    if (auto e = t.validate(); !e.empty()) throw ConfigError(e);  // before any work
    t.base = so.resolve(src);
    t.gains = read_controller_database(opt->gains);
    ClassifierTrainingReport rep;
    ClassifierModel m = train_road_classifier(t, rep);
    YAML::Node prov = provenance_node(t.threads);
    prov["controller_db"] = opt->gains;
    prov["classifier_seed"] = t.seed;
    for (const auto& [k, v] : rep.seeds) prov["road_seeds"][k] = v;
    prov["cv_accuracy"] = rep.cv_accuracy;
    prov["gamma_wheel_acc"] = rep.gamma_wheel;
    prov["gamma_body_acc"] = rep.gamma_body;
    m.provenance = prov;
    const auto& all = rep.tests.back().score;
    std::cerr << std::setprecision(4) << "raisc train-classifier: signal " << m.signal << " (gamma wheel "
              << rep.gamma_wheel << ", body " << rep.gamma_body << "), bands " << fmt_list(rep.bands)
              << ", selected " << fmt_list(rep.selected_features) << ", sigma " << m.pnn.sigma << " (CV accuracy "
              << rep.cv_accuracy << ")\n  testing F-score " << all.f_score << " (paper "
              << paper_value({"classifier", "f_score_testing"}).value_or(NAN) << "), macro-F1 " << all.macro_f1
              << ", validation F-score " << rep.validation.score.f_score << " (paper "
              << paper_value({"classifier", "f_score_validation"}).value_or(NAN) << "), " << rep.train_seconds << " s\n";
    AtomicFileSet files;  // the model and every report file, or none of them
    files.add(opt->out, classifier_text(m));
    if (opt->report_dir.empty()) {
      files.commit();
      return;
    }
    const std::string d = opt->report_dir + "/";
    std::ostringstream idx, scores, roc, conf, val;
    idx << std::setprecision(6) << "signal,road,node,frequency_index,f_lo_hz,f_hi_hz,theta,admissible_eq38,chosen\n";
    for (const auto& r : rep.index) {
      const bool chosen = r.signal == m.signal && std::find(rep.bands.begin(), rep.bands.end(), r.node) != rep.bands.end();
      idx << r.signal << ',' << r.road << ',' << r.node << ',' << frequency_index_of_path(r.node) << ',' << r.f_lo << ','
          << r.f_hi << ',' << r.theta << ',' << (r.admissible ? "true" : "false") << ',' << (chosen ? "true" : "false")
          << '\n';
    }
    scores << std::setprecision(6)
           << "dataset,outputs,rcc,irc,rin,precision,recall,f_score,macro_f1,paper_f_score,precision_A,recall_A,"
              "precision_B,recall_B,precision_C,recall_C\n";
    auto row = [&](const DatasetScore& s, std::optional<double> paper) {
      const auto& c = s.score;
      scores << s.name << ',' << s.truth.size() << ',' << c.rcc << ',' << c.irc << ',' << c.rin << ',' << c.precision
             << ',' << c.recall << ',' << c.f_score << ',' << c.macro_f1 << ',';
      if (paper) scores << *paper;
      for (std::size_t k = 0; k < c.class_precision.size(); ++k)
        scores << ',' << c.class_precision[k] << ',' << c.class_recall[k];
      scores << '\n';
    };
    for (const auto& s : rep.tests) row(s, s.name == "all" ? paper_value({"classifier", "f_score_testing"}) : std::nullopt);
    row(rep.validation, paper_value({"classifier", "f_score_validation"}));
    roc << "class,threshold,fpr,tpr\n";
    for (const auto& p : rep.roc)
      roc << m.class_names[static_cast<std::size_t>(p.cls)] << ',' << p.threshold << ',' << p.fpr << ',' << p.tpr << '\n';
    conf << "dataset,true_class,predicted_class,count\n";
    for (const DatasetScore* s : {&rep.tests.back(), &rep.validation})
      for (std::size_t i = 0; i < s->score.confusion.size(); ++i)
        for (std::size_t j = 0; j < s->score.confusion.size(); ++j)
          conf << s->name << ',' << m.class_names[i] << ',' << m.class_names[j] << ',' << s->score.confusion[i][j] << '\n';
    val << "t_s,true_class,estimated_class,p_A,p_B,p_C\n";
    for (std::size_t i = 0; i < rep.validation.times.size(); ++i) {
      val << rep.validation.times[i] << ',' << m.class_names[static_cast<std::size_t>(rep.validation.truth[i])] << ','
          << (rep.validation.predicted[i] >= 0 ? m.class_names[static_cast<std::size_t>(rep.validation.predicted[i])] : "none");
      for (std::size_t k = 0; k < 3; ++k)
        val << ',' << (rep.validation.probabilities[i].empty() ? NAN : rep.validation.probabilities[i][k]);
      val << '\n';
    }
    files.add(d + "fig6a_insensitive_index.csv", idx.str());
    files.add(d + "classifier_scores.csv", scores.str());
    files.add(d + "fig6b_roc.csv", roc.str());
    files.add(d + "confusion.csv", conf.str());
    files.add(d + "validation_frames.csv", val.str());
    files.commit();
  });
}

void add_classify(CLI::App& app, int& /*exit_code*/) {
  auto model = std::make_shared<std::string>();
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("-");
  CLI::App* cmd = app.add_subcommand(
      "classify",
      "Classify a recorded acceleration signal (CSV: time in s, acceleration in m/s^2, uniformly\n"
      "sampled at or above the classifier rate) frame by frame: one row per output instant with\n"
      "the road class and the class probabilities.");
  cmd->add_option("--model", *model, "classifier model YAML from train-classifier")->required();
  cmd->add_option("--in", *in, "signal CSV")->required();
  cmd->add_option("--out", *out, "frames CSV, or - for stdout (default)");
  cmd->callback([model, in, out] {
    const ClassifierModel m = load_classifier(*model);
    const Recorded r = read_signal_csv(*in, m.rate, m.frame_samples());
    const auto x = preprocess_signal(r.x, r.rate, m);
    std::ostringstream os;
    os << std::setprecision(6) << "t_s,class";
    for (const auto& c : m.class_names) os << ",p_" << c;
    os << '\n';
    for (const auto& f : classify_frames(m, x)) {
      os << r.t.front() + f.t << ',' << (f.has_output ? m.class_names[static_cast<std::size_t>(f.cls)] : "none");
      for (std::size_t k = 0; k < m.class_names.size(); ++k) os << ',' << (f.has_output ? f.probabilities[k] : NAN);
      os << '\n';
    }
    if (*out == "-") std::cout << os.str();
    else write_file_atomically(*out, [&](std::ostream& o) { o << os.str(); });
  });
}

void add_features(CLI::App& app, int& /*exit_code*/) {
  auto model = std::make_shared<std::string>();
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("-");
  CLI::App* cmd = app.add_subcommand(
      "features",
      "The candidate features (Table 1: VAR, SRA, RMS in the time domain and in the model's\n"
      "packet bands) of every frame of a recorded signal, for inspection. Without --model: 200 Hz,\n"
      "1 s frames, 50 % overlap, db4 and every six-level band below 28.3 Hz.");
  cmd->add_option("--model", *model, "classifier model YAML (its rate, frames and bands)");
  cmd->add_option("--in", *in, "signal CSV (time in s, acceleration in m/s^2)")->required();
  cmd->add_option("--out", *out, "CSV, or - for stdout (default)");
  cmd->callback([model, in, out] {
    ClassifierModel m;
    if (!model->empty()) m = load_classifier(*model);
    else {
      const double w = 0.5 * m.rate / 64.0;
      for (int k = 0; (k + 1) * w <= 28.3; ++k) m.bands.push_back(packet_path_for_frequency_index(k, 6));
    }
    const Recorded r = read_signal_csv(*in, m.rate, m.frame_samples());
    const auto x = preprocess_signal(r.x, r.rate, m);
    std::ostringstream os;
    os << std::setprecision(8) << "t_s";
    for (const auto& n : feature_names(m.bands)) os << ',' << n;
    os << '\n';
    for (long end = m.frame_samples(); end <= static_cast<long>(x.size()); end += m.hop_samples()) {
      os << r.t.front() + static_cast<double>(end) / m.rate;
      for (double v : frame_feature_vector(x, static_cast<int>(end), m)) os << ',' << v;
      os << '\n';
    }
    if (*out == "-") std::cout << os.str();
    else write_file_atomically(*out, [&](std::ostream& o) { o << os.str(); });
  });
}

}  // namespace raisc::cli
