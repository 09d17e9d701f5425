#include "core/classify/road_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <boost/math/special_functions/gamma.hpp>

#include "core/classify/frame_features.hpp"
#include "core/config/allowed_keys.hpp"
#include "core/config/config_error.hpp"
#include "core/config/yaml_input.hpp"
#include "core/io/atomic_file.hpp"
#include "core/road/iso8608.hpp"

namespace raisc {

int ClassifierModel::frame_samples() const { return static_cast<int>(std::lround(frame * rate)); }
int ClassifierModel::hop_samples() const {
  return std::max(1, static_cast<int>(std::lround(frame * (1.0 - overlap) * rate)));
}

const std::vector<std::string>& classifier_methods() {
  static const std::vector<std::string> v = {"pnn", "iso_psd"};
  return v;
}

std::string ClassifierModel::validate() const {
  const auto& methods = classifier_methods();
  if (std::find(methods.begin(), methods.end(), method) == methods.end())
    return "classifier.method = " + shown_value(method) + ": must be one of pnn iso_psd";
  if (method == "iso_psd")
    if (auto e = iso.validate(); !e.empty()) return e;
  if (!(std::isfinite(speed_reference) && speed_reference >= 0 && speed_reference <= 500))
    return "speed_reference_kmh: must lie in [0, 500] km/h (0: no speed scaling)";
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
  if (!(std::isfinite(speed_min) && std::isfinite(speed_max) && speed_min >= 0 && speed_min <= speed_max && speed_max <= 500))
    return "speed_range_kmh: must be [lo, hi] with 0 <= lo <= hi <= 500";
  if (class_names.empty() || class_names.size() > 26) return "classes: the model needs 1 to 26 classes";
  for (const auto& c : class_names)
    if (c.empty() || std::count(class_names.begin(), class_names.end(), c) > 1)
      return "classes: names must be non-empty and distinct";
  if (method == "iso_psd") {
    if (class_names != RoadClass::names()) return "classes: an iso_psd model names the ISO 8608 classes A..H";
    return {};
  }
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
  if (pnn.classes != static_cast<int>(class_names.size())) return "pnn: class count does not match classes";
  if (auto e = pnn.validate(); !e.empty()) return e;
  if (pnn.mean.size() != selected.size())
    return "pnn.mean: " + std::to_string(pnn.mean.size()) + " values, but " + std::to_string(selected.size()) +
           " features are selected";
  if (!feature_lo.empty() || !feature_hi.empty()) {
    if (feature_lo.size() != selected.size() || feature_hi.size() != selected.size())
      return "feature_range: lo and hi need one value per selected feature (" + std::to_string(selected.size()) + ")";
    for (std::size_t i = 0; i < selected.size(); ++i)
      if (!(std::isfinite(feature_lo[i]) && std::isfinite(feature_hi[i]) && feature_lo[i] <= feature_hi[i]))
        return "feature_range: lo[" + std::to_string(i) + "] <= hi[" + std::to_string(i) + "] must be finite";
  }
  return {};
}

const char* frame_status_name(FrameStatus s) {
  switch (s) {
    case FrameStatus::none: return "none";
    case FrameStatus::ok: return "ok";
    case FrameStatus::unknown: return "unknown";
  }
  return "?";
}

ClassifierModel iso_psd_model(double mb, double mw, double kt, const ClassifierModel& base) {
  ClassifierModel m;
  m.rate = base.rate;
  m.cutoff = base.cutoff;
  m.filter_order = base.filter_order;
  m.frame = base.frame;
  m.overlap = base.overlap;
  m.method = "iso_psd";
  m.iso = base.iso;
  m.iso.sprung_mass = mb;
  m.iso.unsprung_mass = mw;
  m.iso.tire_stiffness = kt;
  m.class_names = RoadClass::names();
  return m;
}

std::vector<double> preprocess_signal(const std::vector<double>& x, double input_rate, const ClassifierModel& m) {
  if (input_rate < m.rate * (1.0 - 1e-9))
    throw ConfigError("signal sampled at " + std::to_string(input_rate) + " Hz, below the classifier rate of " +
                      std::to_string(m.rate) + " Hz");
  ButterworthLowpass f(m.filter_order, m.cutoff, input_rate);
  const auto y = f.filter(x);
  return std::abs(input_rate - m.rate) < 1e-9 * m.rate ? y : resample_linear(y, input_rate, m.rate);
}

ClassifierInput preprocess_input(const std::vector<double>& wheel_acc, const std::vector<double>& body_acc,
                                 double input_rate, double speed, const ClassifierModel& m) {
  ClassifierInput in;
  if (!wheel_acc.empty()) in.wheel_acc = preprocess_signal(wheel_acc, input_rate, m);
  if (!body_acc.empty()) in.body_acc = preprocess_signal(body_acc, input_rate, m);
  // A channel not given is zeros (a pnn model reads only its own signal).
  in.wheel_acc.resize(std::max(in.wheel_acc.size(), in.body_acc.size()), 0.0);
  in.body_acc.resize(in.wheel_acc.size(), 0.0);
  in.speed = speed;
  in.filter_rate = input_rate;
  return in;
}

std::vector<double> frame_feature_vector(const std::vector<double>& x, int end, const ClassifierModel& m) {
  const int n = m.frame_samples();
  std::vector<double> frame(x.begin() + (end - n), x.begin() + end);
  return frame_features(frame, make_wavelet(m.wavelet), m.levels, m.bands);
}

namespace {

std::string kmh_text(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

/// P(class c) for an iso_psd estimate: the periodogram mean over `bins`
/// bins is G_d(n0) Gamma(bins, 1) / bins, so with a flat prior on log G
/// the true G lies below b with probability Q(bins, bins G_hat / b).
std::vector<double> iso_probabilities(double g, int bins) {
  std::vector<double> p(8, 0.0);
  double below = 0.0;  // P(G < lower limit of class c)
  for (int c = 0; c < 8; ++c) {
    const double upper = c == 7 ? INFINITY : 2.0 * RoadClass::from_index(c).gq0();
    const double cdf = c == 7 ? 1.0 : boost::math::gamma_q(static_cast<double>(bins), bins * g / upper);
    p[static_cast<std::size_t>(c)] = std::max(0.0, cdf - below);
    below = cdf;
  }
  return p;
}

}  // namespace

std::vector<double> model_features(const ClassifierModel& m, const ClassifierInput& in, std::size_t end) {
  std::vector<double> f = frame_feature_vector(in.signal(m.signal), static_cast<int>(end), m);
  if (m.speed_reference > 0) {
    if (!(in.speed > 0)) throw ConfigError("classifier: features scaled to a reference speed need the vehicle speed");
    const double r = m.speed_reference / (in.speed * 3.6);
    for (std::size_t i = 0; i < f.size(); ++i) f[i] *= i % 3 == 0 ? r : std::sqrt(r);  // VAR, SRA, RMS (feature_names order)
  }
  return f;
}

FrameOutput classify_frame(const ClassifierModel& m, const ClassifierInput& in, std::size_t end) {
  FrameOutput o;
  o.t = static_cast<double>(end) / m.rate;
  const int n = m.frame_samples();
  const double v = in.speed;
  const bool known = std::isfinite(v) && v > 0;
  auto unknown = [&](std::string why) {
    o.status = FrameStatus::unknown;
    o.reason = std::move(why);
    return o;
  };
  if (m.needs_speed() && !known) return unknown("no speed: method " + m.method + " needs the vehicle speed");
  if (known && m.speed_max > 0) {
    const double kmh = v * 3.6;
    if (kmh < m.speed_min / (1 + kClassifierSpeedMargin) || kmh > m.speed_max * (1 + kClassifierSpeedMargin))
      return unknown("speed " + kmh_text(kmh) + " km/h outside the trained " + kmh_text(m.speed_min) + "-" +
                     kmh_text(m.speed_max) + " km/h");
  }
  if (m.method == "iso_psd") {
    if (in.body_acc.size() < end) return unknown("no body acceleration: method iso_psd needs both accelerometers");
    const IsoPsdFilter f{m.filter_order, m.cutoff, in.filter_rate > 0 ? in.filter_rate : m.rate};
    const std::size_t b = end - static_cast<std::size_t>(n);
    const IsoPsdEstimate e = estimate_iso_psd(in.wheel_acc.data() + b, in.body_acc.data() + b, n, m.rate, v, m.iso, f);
    o.features = {e.gq0};
    if (e.bins >= m.iso.min_bins && !std::isfinite(e.gq0)) return unknown("the signal is not finite");
    if (e.cls < 0)
      return unknown(std::to_string(e.bins) + " DFT bins in the spatial band at " + kmh_text(v * 3.6) +
                     " km/h (at least " + std::to_string(m.iso.min_bins) + " needed: a longer frame)");
    o.cls = e.cls;
    o.probabilities = iso_probabilities(e.gq0, e.bins);
    o.status = FrameStatus::ok;
    return o;
  }
  o.features = model_features(m, in, end);
  for (double f : o.features)
    if (!std::isfinite(f)) return unknown("the signal is not finite");
  std::vector<double> sel;
  for (int i : m.selected) sel.push_back(o.features[static_cast<std::size_t>(i)]);
  for (std::size_t i = 0; i < m.feature_lo.size(); ++i) {
    const double f = 1 + kClassifierFeatureMargin;
    if (sel[i] > m.feature_hi[i] * f) {
      std::ostringstream os;
      os.precision(4);
      os << "amplitude beyond the training range: " << m.feature_names[static_cast<std::size_t>(m.selected[i])] << " = "
         << sel[i] << ", trained " << m.feature_lo[i] << " to " << m.feature_hi[i];
      return unknown(os.str());
    }
  }
  o.probabilities = m.pnn.probabilities(sel);
  o.cls = static_cast<int>(std::max_element(o.probabilities.begin(), o.probabilities.end()) - o.probabilities.begin());
  o.status = FrameStatus::ok;
  return o;
}

std::vector<FrameOutput> classify_frames(const ClassifierModel& m, const ClassifierInput& in) {
  const int n = m.frame_samples(), hop = m.hop_samples();
  std::vector<FrameOutput> out;
  for (long end = hop; end <= static_cast<long>(in.size()); end += hop) {
    if (end >= n) out.push_back(classify_frame(m, in, static_cast<std::size_t>(end)));
    else {
      FrameOutput o;
      o.t = static_cast<double>(end) / m.rate;
      out.push_back(std::move(o));
    }
  }
  return out;
}

YAML::Node classifier_to_yaml(const ClassifierModel& m) {
  YAML::Node n;
  n["raisc"] = "road_classifier";
  if (m.method != "pnn") n["method"] = m.method;
  n["signal"] = m.signal;
  n["rate_hz"] = m.rate;
  n["cutoff_hz"] = m.cutoff;
  n["filter_order"] = m.filter_order;
  n["frame_s"] = m.frame;
  n["overlap"] = m.overlap;
  n["wavelet"] = m.wavelet;
  n["levels"] = m.levels;
  if (m.speed_reference > 0) n["speed_reference_kmh"] = m.speed_reference;
  if (m.speed_max > 0) {
    n["speed_range_kmh"].push_back(m.speed_min);
    n["speed_range_kmh"].push_back(m.speed_max);
    n["speed_range_kmh"].SetStyle(YAML::EmitterStyle::Flow);
  }
  if (m.method == "iso_psd") {
    YAML::Node i;
    i["sprung_mass"] = m.iso.sprung_mass;
    i["unsprung_mass"] = m.iso.unsprung_mass;
    i["tire_stiffness"] = m.iso.tire_stiffness;
    i["n_min"] = m.iso.n_min;
    i["n_max"] = m.iso.n_max;
    i["periods"] = m.iso.periods;
    i["f_max_fraction"] = m.iso.f_max_fraction;
    i["waviness"] = m.iso.waviness;
    i["min_bins"] = m.iso.min_bins;
    i["tapers"] = m.iso.tapers;
    n["iso_psd"] = i;
    for (const auto& c : m.class_names) n["classes"].push_back(c);
    if (m.provenance) n["provenance"] = m.provenance;
    return n;
  }
  for (const auto& b : m.bands) n["bands"].push_back(b);
  for (const auto& f : m.feature_names) n["features"].push_back(f);
  for (int s : m.selected) n["selected"].push_back(s);
  for (const auto& c : m.class_names) n["classes"].push_back(c);
  if (!m.feature_lo.empty()) {
    for (double v : m.feature_lo) n["feature_range"]["lo"].push_back(v);
    for (double v : m.feature_hi) n["feature_range"]["hi"].push_back(v);
    n["feature_range"]["lo"].SetStyle(YAML::EmitterStyle::Flow);
    n["feature_range"]["hi"].SetStyle(YAML::EmitterStyle::Flow);
  }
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
  check_allowed_keys(n, file, "", {"raisc", "method", "signal", "rate_hz", "cutoff_hz", "filter_order", "frame_s",
                                   "overlap", "wavelet", "levels", "speed_reference_kmh", "speed_range_kmh", "iso_psd",
                                   "bands", "features", "feature_range", "selected", "classes", "pnn", "provenance"});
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
  if (n["method"]) m.method = yaml_as<std::string>(n["method"], file, "method", "pnn or iso_psd");
  if (n["speed_reference_kmh"])
    m.speed_reference = yaml_as<double>(n["speed_reference_kmh"], file, "speed_reference_kmh", "a number");
  if (n["speed_range_kmh"]) {
    const auto r = yaml_as<std::vector<double>>(n["speed_range_kmh"], file, "speed_range_kmh", "[lo, hi] in km/h");
    if (r.size() != 2) yaml_fail(n["speed_range_kmh"], file, "speed_range_kmh: must be [lo, hi] in km/h");
    m.speed_min = r[0];
    m.speed_max = r[1];
  }
  m.class_names = yaml_as<std::vector<std::string>>(need(n, "classes", ""), file, "classes", "a list of class names");
  if (m.method == "iso_psd") {
    for (const char* k : {"bands", "features", "feature_range", "selected", "pnn"})
      if (n[k]) yaml_fail(n[k], file, std::string("key '") + k + "': an iso_psd model has no trained parts");
    const YAML::Node i = need(n, "iso_psd", "");
    check_allowed_keys(i, file, "iso_psd.", {"sprung_mass", "unsprung_mass", "tire_stiffness", "n_min", "n_max",
                                            "periods", "f_max_fraction", "waviness", "min_bins", "tapers"});
    auto num = [&](const char* k, double& v) {
      v = yaml_as<double>(need(i, k, "iso_psd."), file, std::string("iso_psd.") + k, "a number");
    };
    num("sprung_mass", m.iso.sprung_mass);
    num("unsprung_mass", m.iso.unsprung_mass);
    num("tire_stiffness", m.iso.tire_stiffness);
    num("n_min", m.iso.n_min);
    num("n_max", m.iso.n_max);
    num("periods", m.iso.periods);
    num("f_max_fraction", m.iso.f_max_fraction);
    num("waviness", m.iso.waviness);
    m.iso.min_bins = yaml_as<int>(need(i, "min_bins", "iso_psd."), file, "iso_psd.min_bins", "an integer");
    m.iso.tapers = yaml_as<int>(need(i, "tapers", "iso_psd."), file, "iso_psd.tapers", "an integer");
    if (n["provenance"]) m.provenance = n["provenance"];
    if (auto e = m.validate_trained(); !e.empty()) throw ConfigError(file + ": " + e);
    return m;
  }
  if (n["feature_range"]) {
    const YAML::Node r = n["feature_range"];
    check_allowed_keys(r, file, "feature_range.", {"lo", "hi"});
    m.feature_lo = yaml_as<std::vector<double>>(need(r, "lo", "feature_range."), file, "feature_range.lo", "a list of numbers");
    m.feature_hi = yaml_as<std::vector<double>>(need(r, "hi", "feature_range."), file, "feature_range.hi", "a list of numbers");
  }
  if (n["bands"]) m.bands = yaml_as<std::vector<std::string>>(n["bands"], file, "bands", "a list of packet paths");
  m.feature_names = yaml_as<std::vector<std::string>>(need(n, "features", ""), file, "features", "a list of names");
  m.selected = yaml_as<std::vector<int>>(need(n, "selected", ""), file, "selected", "a list of integers");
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

OnlineClassifier::OnlineClassifier(const ClassifierModel& m, double input_rate, double speed)
    : m_(m),
      wheel_filter_(m.filter_order, m.cutoff, input_rate),
      body_filter_(m.filter_order, m.cutoff, input_rate),
      reads_wheel_(m.method == "iso_psd" || m.signal == "wheel_acc"),
      reads_body_(m.method == "iso_psd" || m.signal == "body_acc"),
      ratio_(std::lround(input_rate / m.rate)) {
  if (ratio_ < 1 || std::abs(ratio_ * m.rate - input_rate) > 1e-6 * input_rate)
    throw ConfigError("online classifier: the input rate " + std::to_string(input_rate) +
                      " Hz must be an integer multiple of the classifier rate " + std::to_string(m.rate) + " Hz");
  buf_.speed = speed;
  buf_.filter_rate = input_rate;
}

bool OnlineClassifier::push(double wheel_acc, double body_acc) {
  // Only the channels the model reads are filtered (a step per sample of the loop).
  const double yw = reads_wheel_ ? wheel_filter_.step(wheel_acc) : 0.0;
  const double yb = reads_body_ ? body_filter_.step(body_acc) : 0.0;
  if (count_++ % ratio_ != 0) return false;
  buf_.wheel_acc.push_back(yw);
  buf_.body_acc.push_back(yb);
  const int n = m_.frame_samples();
  if (static_cast<int>(buf_.size()) > 2 * n) {
    buf_.wheel_acc.erase(buf_.wheel_acc.begin(), buf_.wheel_acc.end() - n);
    buf_.body_acc.erase(buf_.body_acc.begin(), buf_.body_acc.end() - n);
  }
  if (++since_output_ < m_.hop_samples()) return false;
  since_output_ = 0;
  if (static_cast<int>(buf_.size()) < n) return true;  // an output instant without output
  const FrameOutput o = classify_frame(m_, buf_, buf_.size());
  if (o.status == FrameStatus::ok) {
    probs_ = o.probabilities;
    cls_ = o.cls;
  }
  return true;
}

}  // namespace raisc
