// raisc train-classifier, classify, features: the road classifier of
// Sect 3.3 (insensitive bands, wavelet-packet features, mRMR, PNN).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/classify/frame_features.hpp"
#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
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

/// A recorded signal: time [s] and acceleration [m/s^2] (two unnamed
/// columns), or named columns such as raisc's own trace.
struct Recorded {
  std::vector<double> t, x, body;  ///< body: empty when not read
  double rate = 0;
  double speed = NAN;  ///< [m/s], NaN when not known
};

/// Reads a recorded signal. A file with a header is read by column names
/// (text columns such as a trace's true_class are ignored): time from t_s
/// (or time_s), the signal from `column`, the body acceleration from
/// body_acc_m_s2 when `want_body`, the speed from speed_kmh when present
/// (`speed_kmh` > 0 overrides it). A file of two columns (with a header
/// that names neither `column` nor the other signal, wheel_acc_m_s2 or
/// body_acc_m_s2, or none) is time and acceleration.
Recorded read_signal_csv(const std::string& path, double min_rate, int min_samples, const std::string& column,
                         bool want_body, double speed_kmh) {
  const TextCsv csv = read_text_csv(path);
  Recorded r;
  const bool named = std::any_of(csv.header.begin(), csv.header.end(), [](const std::string& h) {
    double v;
    return !parse_csv_number(h, v);
  });
  std::vector<std::vector<std::string>> rows = csv.rows;
  std::vector<int> lines = csv.line_of_row;
  std::vector<std::string> header = csv.header;
  if (!named) {  // the header line is the first sample
    rows.insert(rows.begin(), header);
    lines.insert(lines.begin(), lines.empty() ? 1 : lines.front() - 1);
    header = {"t_s", column};
    if (csv.header.size() != 2)
      throw ConfigError(path + ":1: " + std::to_string(csv.header.size()) +
                        " columns without a header, expected 2 (time in s, acceleration in m/s^2) or named columns");
  }
  auto index_of = [&](const std::string& name) -> long {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<long>(i);
    return -1;
  };
  auto need = [&](const std::string& name, const std::string& why) {
    const long i = index_of(name);
    if (i < 0) {
      std::string have;
      for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
      throw ConfigError(path + ":1: no column '" + name + "' (" + why + "; columns: " + have + ")");
    }
    return static_cast<std::size_t>(i);
  };
  // Two named columns without the signal's name: time and acceleration by
  // position, unless the second names the other signal a model can read
  // (a trace's wheel_acc_m_s2 for a body-acceleration model): that is not
  // this model's signal, and the error lists the columns.
  const bool other_signal = header.size() == 2 && (header[1] == "wheel_acc_m_s2" || header[1] == "body_acc_m_s2");
  const bool positional = named && header.size() == 2 && index_of(column) < 0 && !want_body && !other_signal;
  const long tcol = positional ? 0 : index_of("t_s") >= 0 ? index_of("t_s") : index_of("time_s");
  if (tcol < 0) need("t_s", "the time in s");
  const std::size_t ct = static_cast<std::size_t>(tcol), cx = positional ? 1 : need(column, "the signal, --column");
  const long cb = want_body ? static_cast<long>(need("body_acc_m_s2", "the body acceleration, which iso_psd needs")) : -1;
  const long cv = speed_kmh > 0 ? -1 : index_of("speed_kmh");
  auto number = [&](std::size_t row, std::size_t col) {
    const auto& fields = rows[row];
    const std::string where = path + ":" + std::to_string(lines[row]) + ":" + std::to_string(col + 1) + ": column " +
                              header[col] + ": ";
    if (col >= fields.size()) throw ConfigError(where + "missing (the row has " + std::to_string(fields.size()) + " fields)");
    double v;
    if (!parse_csv_number(fields[col], v) || !std::isfinite(v))
      throw ConfigError(where + shown_value(fields[col]) + " must be a finite number");
    return v;
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    r.t.push_back(number(i, ct));
    r.x.push_back(number(i, cx));
    if (cb >= 0) r.body.push_back(number(i, static_cast<std::size_t>(cb)));
    if (cv >= 0) {
      const double v = number(i, static_cast<std::size_t>(cv));
      if (!(v > 0))
        throw ConfigError(path + ":" + std::to_string(lines[i]) + ":" + std::to_string(cv + 1) +
                          ": column speed_kmh: must be > 0 km/h");
      if (i > 0 && std::abs(v - r.speed * 3.6) > 1e-6 * v)
        throw ConfigError(path + ":" + std::to_string(lines[i]) + ":" + std::to_string(cv + 1) +
                          ": column speed_kmh: the speed must be constant over the record (a record per speed)");
      r.speed = v / 3.6;
    }
  }
  if (speed_kmh > 0) r.speed = speed_kmh / 3.6;
  if (r.t.size() < 2) throw ConfigError(path + ": needs at least 2 samples");
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (!(r.t[i] > r.t[i - 1]))
      throw ConfigError(path + ":" + std::to_string(lines[i]) + ":" + std::to_string(ct + 1) +
                        ": time must be strictly increasing");
  const double dt = (r.t.back() - r.t.front()) / static_cast<double>(r.t.size() - 1);
  for (std::size_t i = 1; i < r.t.size(); ++i)
    if (std::abs((r.t[i] - r.t[i - 1]) - dt) > 0.01 * dt)
      throw ConfigError(path + ":" + std::to_string(lines[i]) + ":" + std::to_string(ct + 1) + ": sample spacing " +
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
  struct Options {
    std::string model, method, config, in, out = "-", column = "wheel_acc_m_s2";
    double speed = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "classify",
      "Classify a recorded signal frame by frame: one row per output instant with the road class,\n"
      "the class probabilities and a status (ok, or unknown with the reason when the frame is outside\n"
      "what the model knows). Reads raisc's trace (raisc simulate --trace: named columns, text\n"
      "columns ignored) or two unnamed columns (time in s, acceleration in m/s^2), uniformly sampled\n"
      "at or above the classifier rate. --method iso_psd needs no model: the road PSD is fitted\n"
      "from both accelerometers and the vehicle (docs/classifier.md).");
  cmd->add_option("--model", o->model, "classifier model YAML (train-classifier)");
  cmd->add_option("--method", o->method, "iso_psd: the model-based classifier for the --config vehicle, no --model")
      ->check(CLI::IsMember({"iso_psd"}));
  cmd->add_option("--config", o->config, "scenario YAML whose vehicle the iso_psd method uses (default the paper's)");
  cmd->add_option("--in", o->in, "signal CSV")->required();
  cmd->add_option("--column", o->column, "the signal's column (default wheel_acc_m_s2, the model's signal)");
  auto* speed_opt = cmd->add_option("--speed", o->speed, "vehicle speed [km/h] (else a speed_kmh column; iso_psd and speed-scaled models need it)");
  cmd->add_option("--out", o->out, "frames CSV, or - for stdout (default)");
  cmd->callback([o, speed_opt] {
    if (o->model.empty() == o->method.empty())
      throw ConfigError("classify: give exactly one of --model FILE and --method iso_psd");
    if (speed_opt->count() > 0 && !(o->speed > 0 && o->speed <= 300))
      throw ConfigError("--speed " + shown_value(std::to_string(o->speed)) + ": must lie in (0, 300] km/h");
    ClassifierModel m;
    if (!o->model.empty()) {
      if (!o->config.empty()) throw ConfigError("classify: --config is for --method iso_psd (a model file holds its vehicle)");
      m = load_classifier(o->model);
    } else {
      ScenarioOptions so;
      so.config_file = o->config;
      ConfigSources src;
      const ScenarioConfig c = so.resolve(src);
      // A half or full car's classifier reads its front corner (docs/vehicle.md).
      const VehicleParams q = c.vehicle.corner_car(0);
      m = iso_psd_model(q.sprung_mass, q.unsprung_mass, q.tire_stiffness);
    }
    const bool iso = m.method == "iso_psd";
    std::string column = o->column;
    if (!iso && m.signal == "body_acc" && column == "wheel_acc_m_s2") column = "body_acc_m_s2";
    const Recorded r = read_signal_csv(o->in, m.rate, m.frame_samples(), column, iso, o->speed);
    if (m.needs_speed() && !(r.speed > 0))
      throw ConfigError(o->in + ": method " + m.method + (iso ? "" : " with speed-scaled features") +
                        " needs the vehicle speed: give --speed KMH or a speed_kmh column");
    const bool body_signal = !iso && m.signal == "body_acc";  // the column read is the body's
    const std::vector<double> none;
    const ClassifierInput in = preprocess_input(body_signal ? none : r.x, body_signal ? r.x : r.body, r.rate, r.speed, m);
    std::ostringstream os;
    os << std::setprecision(6) << "t_s,class";
    for (const auto& c : m.class_names) os << ",p_" << c;
    os << ",status,reason\n";
    for (const auto& f : classify_frames(m, in)) {
      CsvRow row(6);
      row << r.t.front() + f.t << (f.has_output() ? m.class_names[static_cast<std::size_t>(f.cls)] : std::string());
      for (std::size_t k = 0; k < m.class_names.size(); ++k) {
        if (f.has_output()) row << f.probabilities[k];
        else row << std::string();
      }
      row << std::string(frame_status_name(f.status)) << f.reason;
      os << row.str() << '\n';
    }
    write_table(o->out, os.str(), 1);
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
    if (m.method != "pnn") throw ConfigError(*model + ": features are those of a pnn model (this one is " + m.method + ")");
    const Recorded r = read_signal_csv(*in, m.rate, m.frame_samples(),
                                       m.signal == "body_acc" ? "body_acc_m_s2" : "wheel_acc_m_s2", false, 0);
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
    write_table(*out, os.str(), 1);
  });
}

void add_classifier_robustness(CLI::App& app, int& /*exit_code*/) {
  struct Options {
    ScenarioOptions scenario;
    RobustnessGrid grid;
    std::string model, gains = RAISC_SOURCE_DIR "/studies/gains/paper_table2.yaml", out = "-";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "classifier-robustness",
      "Frames right per cell of designs x speeds x road classes (roads of their own seed), for a\n"
      "trained pnn model and the model-based iso_psd on the same closed-loop records: one row per\n"
      "method and cell (docs/classifier.md \"Robustness\"). The same keys are a study's robustness:\n"
      "section (kind classifier-robustness).");
  o->scenario.add_to(*cmd, 0);
  FieldRegistry reg;
  describe_classifier_robustness(o->grid, reg);
  auto flags = OptionFlags::add(*cmd, reg, [o] { return o->grid.validate(); });
  cmd->add_option("--model", o->model, "pnn classifier model YAML (train-classifier)")->required();
  cmd->add_option("--controller-db", o->gains, "controller database of the TYPE:SET designs (default the paper's Table 2)");
  cmd->add_option("--out", o->out, "grid CSV, or - for stdout (default)");
  cmd->add_option("--threads", o->grid.threads, "OpenMP threads (default all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->callback([o, flags] {
    flags->apply();
    ConfigSources src;
    const ScenarioConfig base = o->scenario.resolve(src);
    const ControllerDatabase db = read_controller_database(o->gains);
    const auto models = robustness_models(load_classifier(o->model), base.vehicle);
    RobustnessGrid g = o->grid;
    ProgressLine line;
    g.progress = [&](std::size_t done, std::size_t total) {
      line.show("[classifier-robustness] " + std::to_string(done) + "/" + std::to_string(total) + " cells");
    };
    const auto cells = evaluate_robustness(base, db, {&models[0], &models[1]}, g);
    line.finish();
    std::cerr << "raisc classifier-robustness: " << robustness_summary(cells);
    const std::string text = robustness_csv(cells);
    write_table(o->out, text, g.threads);
  });
}

}  // namespace raisc::cli
