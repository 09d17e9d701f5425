// raisc train-classifier, classify, features: the road classifier of
// Sect 3.3 (insensitive bands, wavelet-packet features, mRMR, PNN).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/classify/frame_features.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/signal/wavelet_packet.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/option_flags.hpp"
#include "studies/cli/progress_line.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"
#include "studies/workflow/classifier_workflow.hpp"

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


}  // namespace

void add_train_classifier(CLI::App& app, int& /*exit_code*/) {
  auto opt = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train-classifier",
      "Build the road classifier (Sect 3.3, Table 3): insensitive index of wheel and body\n"
      "acceleration under controller sets C_A, C_B, C_C (eq 36-39), the three insensitive packet\n"
      "bands, 12 features (Table 1), mRMR selection, a PNN with sigma by cross-validation; then\n"
      "the testing set (nine road-controller pairs) and the A-B-C validation run. The same keys\n"
      "are a study's classifier: section (docs/studies.md).");
  opt->scenario.add_to(*cmd, ScenarioOptions::kSpeed);  // roads, durations, seeds and gains are the training's own
  FieldRegistry reg;
  describe_classifier_training(opt->t, reg);
  auto flags = OptionFlags::add(*cmd, reg, [opt] { return opt->t.validate(); });
  cmd->add_option("--controller-db", opt->gains, "controller database with sets A, B, C (default the paper's Table 2)");
  cmd->add_option("--out", opt->out, "classifier model YAML (default classifier.yaml)");
  cmd->add_option("--report-dir", opt->report_dir,
                  "write classifier_scores.csv, fig6a_insensitive_index.csv, fig6b_roc.csv, confusion.csv, "
                  "validation_frames.csv here");
  cmd->add_option("--threads", opt->t.threads, "OpenMP threads (default all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->callback([opt, flags] {
    flags->apply();  // before any work
    ConfigSources src;
    ScenarioOptions so = opt->scenario;
    if (so.controller.empty()) so.controller = "hosm";
    ClassifierTrainingConfig t = opt->t;
    t.base = so.resolve(src);
    t.gains = read_controller_database(opt->gains);
    YAML::Node prov = provenance_node(t.threads);
    prov["controller_db"] = opt->gains;
    ProgressLine line;
    t.progress = [&](std::size_t done, std::size_t total) {
      line.show("[train-classifier] " + std::to_string(done) + "/" + std::to_string(total) + " closed-loop runs");
    };
    const TrainedClassifier c = train_classifier(t, prov);
    line.finish();
    std::cerr << "raisc train-classifier: " << classifier_summary(c) << "\n";
    ClassifierFiles paths;
    paths.model = opt->out;
    if (!opt->report_dir.empty()) {
      const std::string d = opt->report_dir + "/";
      paths.scores = d + "classifier_scores.csv";
      paths.fig6a = d + "fig6a_insensitive_index.csv";
      paths.roc = d + "fig6b_roc.csv";
      paths.confusion = d + "confusion.csv";
      paths.validation = d + "validation_frames.csv";
    }
    AtomicFileSet files;  // the model and every report file, or none of them
    add_classifier_files(files, paths, c);
    commit_with_provenance(files, t.threads);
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
    else {
      AtomicFileSet files;
      files.add(*out, os.str());
      commit_with_provenance(files, 1);
    }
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
    else {
      AtomicFileSet files;
      files.add(*out, os.str());
      commit_with_provenance(files, 1);
    }
  });
}

}  // namespace raisc::cli
