#include "core/classify/road_classifier.hpp"

#include <cmath>
#include <fstream>

#include "core/classify/frame_features.hpp"
#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"

namespace raisc {

int ClassifierModel::frame_samples() const { return static_cast<int>(std::lround(frame * rate)); }
int ClassifierModel::hop_samples() const {
  return std::max(1, static_cast<int>(std::lround(frame * (1.0 - overlap) * rate)));
}

std::string ClassifierModel::validate() const {
  if (signal != "wheel_acc" && signal != "body_acc") return "classifier.signal = " + signal + ": must be wheel_acc or body_acc";
  if (!(rate > 0)) return "classifier.rate: must be > 0 Hz";
  if (!(cutoff > 0 && cutoff < 0.5 * rate)) return "classifier.cutoff: must lie in (0, rate/2)";
  if (!(frame > 0)) return "classifier.frame: must be > 0 s";
  if (!(overlap >= 0 && overlap < 1)) return "classifier.overlap: must lie in [0, 1)";
  if (frame_samples() < (1 << levels) / 4)
    return "classifier.frame: " + std::to_string(frame_samples()) + " samples are too few for " +
           std::to_string(levels) + " packet levels";
  if (levels < 1 || levels > 10) return "classifier.levels: must be in [1, 10]";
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
  auto need = [&](const char* key) {
    if (!n[key]) throw ConfigError(file + ": missing key '" + key + "' (not a raisc road classifier?)");
    return n[key];
  };
  if (!n.IsMap() || !n["raisc"] || n["raisc"].as<std::string>() != "road_classifier")
    throw ConfigError(file + ": missing 'raisc: road_classifier' (not a raisc road classifier model)");
  static const char* known[] = {"raisc", "signal", "rate_hz", "cutoff_hz", "filter_order", "frame_s", "overlap",
                                "wavelet", "levels", "bands", "features", "selected", "classes", "pnn", "provenance"};
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(std::begin(known), std::end(known), k) == std::end(known))
      throw ConfigError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": unknown key '" + k + "'");
  }
  ClassifierModel m;
  try {
    m.signal = need("signal").as<std::string>();
    m.rate = need("rate_hz").as<double>();
    m.cutoff = need("cutoff_hz").as<double>();
    m.filter_order = need("filter_order").as<int>();
    m.frame = need("frame_s").as<double>();
    m.overlap = need("overlap").as<double>();
    m.wavelet = need("wavelet").as<std::string>();
    m.levels = need("levels").as<int>();
    m.bands = n["bands"] ? n["bands"].as<std::vector<std::string>>() : std::vector<std::string>{};
    m.feature_names = need("features").as<std::vector<std::string>>();
    m.selected = need("selected").as<std::vector<int>>();
    m.class_names = need("classes").as<std::vector<std::string>>();
    const YAML::Node p = need("pnn");
    m.pnn.sigma = p["sigma"].as<double>();
    m.pnn.mean = p["mean"].as<std::vector<double>>();
    m.pnn.stddev = p["stddev"].as<std::vector<double>>();
    m.pnn.labels = p["labels"].as<std::vector<int>>();
    m.pnn.patterns = p["patterns"].as<std::vector<std::vector<double>>>();
    m.pnn.classes = static_cast<int>(m.class_names.size());
    if (n["provenance"]) m.provenance = n["provenance"];
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": bad value: " + e.msg);
  }
  if (auto e = m.validate(); !e.empty()) throw ConfigError(file + ": " + e);
  make_wavelet(m.wavelet);
  for (int s : m.selected)
    if (s < 0 || s >= static_cast<int>(m.feature_names.size())) throw ConfigError(file + ": selected feature out of range");
  if (m.pnn.patterns.size() != m.pnn.labels.size() || m.pnn.mean.size() != m.selected.size())
    throw ConfigError(file + ": PNN patterns, labels and features do not agree");
  return m;
}

void save_classifier(const std::string& path, const ClassifierModel& m) {
  YAML::Emitter em;
  em.SetDoublePrecision(12);
  em << classifier_to_yaml(m);
  write_file_atomically(path, [&](std::ostream& os) { os << em.c_str() << "\n"; });
}

ClassifierModel load_classifier(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file for reading");
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  return classifier_from_yaml(n, path);
}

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
