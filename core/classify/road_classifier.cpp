#include "core/classify/road_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/classify/frame_features.hpp"
#include "core/config/allowed_keys.hpp"
#include "core/config/config_error.hpp"
#include "core/config/yaml_input.hpp"
#include "core/io/atomic_file.hpp"

namespace raisc {

int ClassifierModel::frame_samples() const { return static_cast<int>(std::lround(frame * rate)); }
int ClassifierModel::hop_samples() const {
  return std::max(1, static_cast<int>(std::lround(frame * (1.0 - overlap) * rate)));
}

std::string ClassifierModel::validate() const {
  if (signal != "wheel_acc" && signal != "body_acc")
    return "classifier.signal = " + shown_value(signal) + ": must be wheel_acc or body_acc";
  if (!(std::isfinite(rate) && rate > 0 && rate <= 1e5)) return "classifier.rate: must lie in (0, 1e5] Hz";
  if (!(std::isfinite(cutoff) && cutoff > 0 && cutoff < 0.5 * rate)) return "classifier.cutoff: must lie in (0, rate/2)";
  if (filter_order < 1 || filter_order > 12) return "classifier.filter_order: must lie in [1, 12]";
  if (!(std::isfinite(frame) && frame > 0 && frame <= 3600)) return "classifier.frame: must lie in (0, 3600] s";
  if (!(overlap >= 0 && overlap < 1)) return "classifier.overlap: must lie in [0, 1)";
  if (levels < 1 || levels > 10) return "classifier.levels: must be in [1, 10]";
  if (frame_samples() < std::max(2, (1 << levels) / 4))
    return "classifier.frame: " + std::to_string(frame_samples()) + " samples are too few for " +
           std::to_string(levels) + " packet levels";
  return {};
}

std::string ClassifierModel::validate_trained() const {
  if (auto e = validate(); !e.empty()) return e;
  try {
    make_wavelet(wavelet);
  } catch (const ConfigError& e) {
    return std::string("wavelet: ") + e.what();
  }
  for (const auto& b : bands) {
    if (static_cast<int>(b.size()) != levels || b.find_first_not_of("ad") != std::string::npos)
      return "bands: " + shown_value(b) + " is not a level-" + std::to_string(levels) + " packet path of 'a' and 'd'";
    if (std::count(bands.begin(), bands.end(), b) > 1) return "bands: " + shown_value(b) + " appears twice";
  }
  if (feature_names != raisc::feature_names(bands))
    return "features: the list does not match the bands (expected VAR, SRA, RMS of the time domain and of each band)";
  if (selected.empty()) return "selected: the model selects no feature";
  for (std::size_t i = 0; i < selected.size(); ++i) {
    if (selected[i] < 0 || selected[i] >= static_cast<int>(feature_names.size()))
      return "selected[" + std::to_string(i) + "] = " + std::to_string(selected[i]) + ": must lie in [0, " +
             std::to_string(feature_names.size() - 1) + "] (an index into features)";
    if (std::count(selected.begin(), selected.end(), selected[i]) > 1)
      return "selected: feature " + std::to_string(selected[i]) + " appears twice";
  }
  if (class_names.empty() || class_names.size() > 26) return "classes: the model needs 1 to 26 classes";
  for (const auto& c : class_names)
    if (c.empty() || std::count(class_names.begin(), class_names.end(), c) > 1)
      return "classes: names must be non-empty and distinct";
  if (pnn.classes != static_cast<int>(class_names.size())) return "pnn: class count does not match classes";
  if (auto e = pnn.validate(); !e.empty()) return e;
  if (pnn.mean.size() != selected.size())
    return "pnn.mean: " + std::to_string(pnn.mean.size()) + " values, but " + std::to_string(selected.size()) +
           " features are selected";
  return {};
}

std::vector<double> preprocess_signal(const std::vector<double>& x, double input_rate, const ClassifierModel& m) {
  if (input_rate < m.rate * (1.0 - 1e-9))
    throw ConfigError("signal sampled at " + std::to_string(input_rate) + " Hz, below the classifier rate of " +
                      std::to_string(m.rate) + " Hz");
  ButterworthLowpass f(m.filter_order, m.cutoff, input_rate);
  const auto y = f.filter(x);
  return std::abs(input_rate - m.rate) < 1e-9 * m.rate ? y : resample_linear(y, input_rate, m.rate);
}

std::vector<double> frame_feature_vector(const std::vector<double>& x, int end, const ClassifierModel& m) {
  const int n = m.frame_samples();
  std::vector<double> frame(x.begin() + (end - n), x.begin() + end);
  return frame_features(frame, make_wavelet(m.wavelet), m.levels, m.bands);
}

std::vector<FrameOutput> classify_frames(const ClassifierModel& m, const std::vector<double>& x) {
  const int n = m.frame_samples(), hop = m.hop_samples();
  std::vector<FrameOutput> out;
  for (long end = hop; end <= static_cast<long>(x.size()); end += hop) {
    FrameOutput o;
    o.t = static_cast<double>(end) / m.rate;
    if (end >= n) {
      o.features = frame_feature_vector(x, static_cast<int>(end), m);
      std::vector<double> sel;
      for (int i : m.selected) sel.push_back(o.features[static_cast<std::size_t>(i)]);
      o.probabilities = m.pnn.probabilities(sel);
      o.cls = static_cast<int>(std::max_element(o.probabilities.begin(), o.probabilities.end()) - o.probabilities.begin());
      o.has_output = true;
    }
    out.push_back(std::move(o));
  }
  return out;
}

YAML::Node classifier_to_yaml(const ClassifierModel& m) {
  YAML::Node n;
  n["raisc"] = "road_classifier";
  n["signal"] = m.signal;
  n["rate_hz"] = m.rate;
  n["cutoff_hz"] = m.cutoff;
  n["filter_order"] = m.filter_order;
  n["frame_s"] = m.frame;
  n["overlap"] = m.overlap;
  n["wavelet"] = m.wavelet;
  n["levels"] = m.levels;
  for (const auto& b : m.bands) n["bands"].push_back(b);
  for (const auto& f : m.feature_names) n["features"].push_back(f);
  for (int s : m.selected) n["selected"].push_back(s);
  for (const auto& c : m.class_names) n["classes"].push_back(c);
  YAML::Node p;
  p["sigma"] = m.pnn.sigma;
  for (double v : m.pnn.mean) p["mean"].push_back(v);
  for (double v : m.pnn.stddev) p["stddev"].push_back(v);
  for (int l : m.pnn.labels) p["labels"].push_back(l);
  for (const auto& row : m.pnn.patterns) {
    YAML::Node r(YAML::NodeType::Sequence);
    for (double v : row) r.push_back(v);
    r.SetStyle(YAML::EmitterStyle::Flow);
    p["patterns"].push_back(r);
  }
  n["pnn"] = p;
  if (m.provenance) n["provenance"] = m.provenance;
  return n;
}

ClassifierModel classifier_from_yaml(const YAML::Node& n, const std::string& file) {
  check_yaml_tree(n, file);
  if (!n.IsMap() || !n["raisc"] || !n["raisc"].IsScalar() || n["raisc"].Scalar() != "road_classifier")
    throw ConfigError(file + ": missing 'raisc: road_classifier' (not a raisc road classifier model)");
  check_allowed_keys(n, file, "", {"raisc", "signal", "rate_hz", "cutoff_hz", "filter_order", "frame_s", "overlap",
                                   "wavelet", "levels", "bands", "features", "selected", "classes", "pnn", "provenance"});
  auto need = [&](const YAML::Node& map, const char* key, const std::string& where) {
    if (!map[key]) yaml_fail(map, file, "missing key '" + where + key + "' (not a raisc road classifier?)");
    return map[key];
  };
  ClassifierModel m;
  m.signal = yaml_as<std::string>(need(n, "signal", ""), file, "signal", "wheel_acc or body_acc");
  m.rate = yaml_as<double>(need(n, "rate_hz", ""), file, "rate_hz", "a number");
  m.cutoff = yaml_as<double>(need(n, "cutoff_hz", ""), file, "cutoff_hz", "a number");
  m.filter_order = yaml_as<int>(need(n, "filter_order", ""), file, "filter_order", "an integer");
  m.frame = yaml_as<double>(need(n, "frame_s", ""), file, "frame_s", "a number");
  m.overlap = yaml_as<double>(need(n, "overlap", ""), file, "overlap", "a number");
  m.wavelet = yaml_as<std::string>(need(n, "wavelet", ""), file, "wavelet", "a wavelet name");
  m.levels = yaml_as<int>(need(n, "levels", ""), file, "levels", "an integer");
  if (n["bands"]) m.bands = yaml_as<std::vector<std::string>>(n["bands"], file, "bands", "a list of packet paths");
  m.feature_names = yaml_as<std::vector<std::string>>(need(n, "features", ""), file, "features", "a list of names");
  m.selected = yaml_as<std::vector<int>>(need(n, "selected", ""), file, "selected", "a list of integers");
  m.class_names = yaml_as<std::vector<std::string>>(need(n, "classes", ""), file, "classes", "a list of class names");
  const YAML::Node p = need(n, "pnn", "");
  check_allowed_keys(p, file, "pnn.", {"sigma", "mean", "stddev", "labels", "patterns"});
  m.pnn.sigma = yaml_as<double>(need(p, "sigma", "pnn."), file, "pnn.sigma", "a number");
  m.pnn.mean = yaml_as<std::vector<double>>(need(p, "mean", "pnn."), file, "pnn.mean", "a list of numbers");
  m.pnn.stddev = yaml_as<std::vector<double>>(need(p, "stddev", "pnn."), file, "pnn.stddev", "a list of numbers");
  m.pnn.labels = yaml_as<std::vector<int>>(need(p, "labels", "pnn."), file, "pnn.labels", "a list of integers");
  m.pnn.patterns = yaml_as<std::vector<std::vector<double>>>(need(p, "patterns", "pnn."), file, "pnn.patterns",
                                                             "a list of lists of numbers");
  m.pnn.classes = static_cast<int>(m.class_names.size());
  if (n["provenance"]) m.provenance = n["provenance"];
  if (auto e = m.validate_trained(); !e.empty()) throw ConfigError(file + ": " + e);
  return m;
}

std::string classifier_text(const ClassifierModel& m) {
  YAML::Emitter em;
  em.SetDoublePrecision(17);  // exact: the model run online is the model trained
  em << classifier_to_yaml(m);
  return std::string(em.c_str()) + "\n";
}

void save_classifier(const std::string& path, const ClassifierModel& m) {
  const std::string text = classifier_text(m);
  write_file_atomically(path, [&](std::ostream& os) { os << text; });
}

ClassifierModel load_classifier(const std::string& path) { return classifier_from_yaml(load_yaml_input(path), path); }

OnlineClassifier::OnlineClassifier(const ClassifierModel& m, double input_rate)
    : m_(m), filter_(m.filter_order, m.cutoff, input_rate), ratio_(std::lround(input_rate / m.rate)) {
  if (ratio_ < 1 || std::abs(ratio_ * m.rate - input_rate) > 1e-6 * input_rate)
    throw ConfigError("online classifier: the input rate " + std::to_string(input_rate) +
                      " Hz must be an integer multiple of the classifier rate " + std::to_string(m.rate) + " Hz");
}

bool OnlineClassifier::push(double x) {
  const double y = filter_.step(x);
  if (count_++ % ratio_ != 0) return false;
  buf_.push_back(y);
  const int n = m_.frame_samples();
  if (static_cast<int>(buf_.size()) > 2 * n) buf_.erase(buf_.begin(), buf_.end() - n);
  if (++since_output_ < m_.hop_samples()) return false;
  since_output_ = 0;
  if (static_cast<int>(buf_.size()) < n) return true;  // an output instant without output
  const auto f = frame_feature_vector(buf_, static_cast<int>(buf_.size()), m_);
  std::vector<double> sel;
  for (int i : m_.selected) sel.push_back(f[static_cast<std::size_t>(i)]);
  probs_ = m_.pnn.probabilities(sel);
  cls_ = static_cast<int>(std::max_element(probs_.begin(), probs_.end()) - probs_.begin());
  return true;
}

}  // namespace raisc
