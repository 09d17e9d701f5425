#pragma once
// The road classifier of Sect 3.3 (Fig 3a): the measured acceleration is
// low-pass filtered (Butterworth, Table 3's 50 Hz), resampled to the
// classifier rate (200 Hz: Table 3's 50 Hz cut-off and "100 points = 50 %
// overlap of a 1 s frame" need it; the text's "100 Hz" contradicts them),
// cut into frames of lambda seconds with the given overlap, and each frame's
// selected features go to a PNN that names the road class.
//
// Output instants: every hop = lambda (1 - overlap) seconds, t = hop, 2 hop,
// ...; the frame of instant t is (t - lambda, t]; before t = lambda there is
// no output (the paper's RIN in the first second).
//
// Two methods (`method`): pnn, the paper's, and iso_psd, the model-based
// reconstruction of core/classify/iso_psd.hpp (no training). Either gives a
// frame the status ok or unknown (with the reason) when the frame lies
// outside what the model knows: a speed outside the trained range, a
// selected feature beyond the trained range (pnn), too few DFT bins in the
// spatial band (iso_psd).
#include <limits>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/classify/iso_psd.hpp"
#include "core/classify/pnn.hpp"
#include "core/signal/butterworth.hpp"
#include "core/signal/wavelet_packet.hpp"

namespace raisc {

/// A frame is 'unknown' when its speed lies outside the trained range widened
/// by this fraction on either side [-].
inline constexpr double kClassifierSpeedMargin = 0.1;
/// ... or when a selected feature lies above hi * (1 + this margin), hi the
/// largest value it took in training [-]. Only above: a frame quieter than
/// every training frame (a road smoother than the smoothest class, the
/// start of a record) is left to the PNN, which names the smoothest class.
inline constexpr double kClassifierFeatureMargin = 0.5;

/// The classification methods, by name (the model file's `method`).
const std::vector<std::string>& classifier_methods();

struct ClassifierModel {
  std::string method = "pnn";        ///< pnn (trained, Sect 3.3) or iso_psd (model-based, no training)
  std::string signal = "wheel_acc";  ///< wheel_acc (unsprung) or body_acc (sprung) [m/s^2]
  double rate = 200.0;               ///< classifier sample rate [Hz]
  double cutoff = 50.0;              ///< anti-alias low-pass cut-off [Hz]
  int filter_order = 4;              ///< Butterworth order
  double frame = 1.0;                ///< lambda [s]
  double overlap = 0.5;              ///< fraction of a frame shared with the previous one
  std::string wavelet = "db4";
  int levels = 6;
  std::vector<std::string> bands;          ///< chosen packet nodes (Omega_1..3)
  std::vector<std::string> feature_names;  ///< all candidate features
  std::vector<int> selected;               ///< indices into feature_names (mRMR)
  std::vector<std::string> class_names = {"A", "B", "C"};
  Pnn pnn;                                 ///< on the selected features
  /// > 0: the features are scaled to this speed [km/h] before the PNN: VAR by
  /// v_ref / v, SRA and RMS by sqrt(v_ref / v). The road's temporal velocity
  /// PSD is (2 pi n0)^2 G_q(n0) v for W = 2 (eq 3), white in the road's band,
  /// so a linear car's response features scale exactly so.
  double speed_reference = 0.0;
  double speed_min = 0.0, speed_max = 0.0;  ///< trained speeds [km/h]; 0, 0: not recorded (no check)
  std::vector<double> feature_lo, feature_hi;  ///< trained range of each selected feature; empty: no check
  IsoPsdParams iso;                        ///< method iso_psd: the vehicle and the band
  YAML::Node provenance;

  bool needs_speed() const { return method == "iso_psd" || speed_reference > 0; }

  int frame_samples() const;
  int hop_samples() const;
  /// The options' rules (signal, rates, filter, frame, overlap, levels), "" if none.
  std::string validate() const;
  /// validate() and the trained parts cross-checked: bands are level-`levels`
  /// packet paths, feature_names are those of the bands, selected indices
  /// in range and distinct, class names distinct, and the PNN consistent
  /// with both (Pnn::validate, one mean per selected feature, one class per
  /// name). A model that passes cannot read out of bounds.
  std::string validate_trained() const;
};

/// The classifier's input at the model rate: both accelerometers [m/s^2]
/// (pnn reads the model's signal, iso_psd both), the vehicle speed [m/s]
/// (empty: not known), and the rate the anti-alias filter ran at [Hz].
struct ClassifierInput {
  std::vector<double> wheel_acc, body_acc;
  double speed = std::numeric_limits<double>::quiet_NaN();  ///< [m/s], NaN: not known
  double filter_rate = 0.0;
  std::size_t size() const { return wheel_acc.size(); }
  const std::vector<double>& signal(const std::string& name) const {
    return name == "body_acc" ? body_acc : wheel_acc;
  }
};

/// Anti-alias filter at the input rate, then linear resampling to the model rate.
std::vector<double> preprocess_signal(const std::vector<double>& x, double input_rate, const ClassifierModel& m);
/// Both accelerometers through preprocess_signal, with the speed [m/s]; a
/// channel given empty is zeros of the other's length.
ClassifierInput preprocess_input(const std::vector<double>& wheel_acc, const std::vector<double>& body_acc,
                                 double input_rate, double speed, const ClassifierModel& m);

/// All candidate features of the frame ending at sample `end` (exclusive).
std::vector<double> frame_feature_vector(const std::vector<double>& x, int end, const ClassifierModel& m);

/// The candidate features of the frame ending at `end` as the PNN reads
/// them: frame_feature_vector of the model's signal, scaled to the model's
/// speed_reference when it has one (the input's speed must be known then).
std::vector<double> model_features(const ClassifierModel& m, const ClassifierInput& in, std::size_t end);

/// none: an output instant before the first complete frame.
enum class FrameStatus { none, ok, unknown };
const char* frame_status_name(FrameStatus s);

struct FrameOutput {
  double t = 0.0;  ///< output instant [s]
  FrameStatus status = FrameStatus::none;
  std::string reason;  ///< why a frame is unknown
  int cls = -1;        ///< index into class_names when ok
  std::vector<double> probabilities;  ///< when ok
  std::vector<double> features;  ///< pnn: every candidate feature (speed-scaled); iso_psd: G_d(n0) [m^3]
  bool has_output() const { return status == FrameStatus::ok; }
};

/// The frame of samples [end - frame_samples, end) of `in` (end >= frame_samples).
FrameOutput classify_frame(const ClassifierModel& m, const ClassifierInput& in, std::size_t end);

/// Classifies an input already at the model rate (t = k / rate).
std::vector<FrameOutput> classify_frames(const ClassifierModel& m, const ClassifierInput& in);

/// The model of method iso_psd for a vehicle (its masses and tyre), with
/// the preprocessing options of `base` (rate, filter, frame, overlap).
ClassifierModel iso_psd_model(double sprung_mass, double unsprung_mass, double tire_stiffness,
                              const ClassifierModel& base = {});

/// The model as YAML and back (strict on the keys it knows).
YAML::Node classifier_to_yaml(const ClassifierModel& m);
ClassifierModel classifier_from_yaml(const YAML::Node& n, const std::string& file);
void save_classifier(const std::string& path, const ClassifierModel& m);
/// The model file's text (for a command that commits several files together).
std::string classifier_text(const ClassifierModel& m);
ClassifierModel load_classifier(const std::string& path);

/// Streaming classifier for the closed loop: feed the measured signal at the
/// simulator rate; a new class is available at every hop.
class OnlineClassifier {
 public:
  /// speed [m/s] of the run (NaN: not known; the methods that need it then
  /// give 'unknown' frames).
  OnlineClassifier(const ClassifierModel& m, double input_rate,
                   double speed = std::numeric_limits<double>::quiet_NaN());
  /// Returns true when this sample completed an output instant.
  bool push(double wheel_acc, double body_acc);
  int current_class() const { return cls_; }  ///< the last ok frame's class, -1 before the first
  const std::vector<double>& probabilities() const { return probs_; }

 private:
  const ClassifierModel& m_;
  ButterworthLowpass wheel_filter_, body_filter_;
  bool reads_wheel_, reads_body_;  ///< the channels the model reads (the others stay zero)
  long ratio_;      ///< input samples per model sample
  long count_ = 0;  ///< input samples seen
  ClassifierInput buf_;  ///< model-rate samples
  long since_output_ = 0;
  int cls_ = -1;
  std::vector<double> probs_;
};

}  // namespace raisc
