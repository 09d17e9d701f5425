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
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/classify/pnn.hpp"
#include "core/signal/butterworth.hpp"
#include "core/signal/wavelet_packet.hpp"

namespace raisc {

struct ClassifierModel {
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
  YAML::Node provenance;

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

/// Anti-alias filter at the input rate, then linear resampling to the model rate.
std::vector<double> preprocess_signal(const std::vector<double>& x, double input_rate, const ClassifierModel& m);

/// All candidate features of the frame ending at sample `end` (exclusive).
std::vector<double> frame_feature_vector(const std::vector<double>& x, int end, const ClassifierModel& m);

struct FrameOutput {
  double t = 0.0;           ///< output instant [s]
  bool has_output = false;  ///< false before the first complete frame
  int cls = -1;
  std::vector<double> probabilities;
  std::vector<double> features;  ///< every candidate feature
};

/// Classifies a signal already at the model rate (t = k / rate).
std::vector<FrameOutput> classify_frames(const ClassifierModel& m, const std::vector<double>& x);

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
  OnlineClassifier(const ClassifierModel& m, double input_rate);
  /// Returns true when this sample completed an output instant.
  bool push(double x);
  int current_class() const { return cls_; }  ///< -1 before the first frame
  const std::vector<double>& probabilities() const { return probs_; }

 private:
  const ClassifierModel& m_;
  ButterworthLowpass filter_;
  long ratio_;      ///< input samples per model sample
  long count_ = 0;  ///< input samples seen
  std::vector<double> buf_;  ///< model-rate samples
  long since_output_ = 0;
  int cls_ = -1;
  std::vector<double> probs_;
};

}  // namespace raisc
