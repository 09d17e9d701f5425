#pragma once
// Building the road classifier from simulations (Sect 3.3, 4.2, Table 3):
//
// 1. insensitive index (eq 36-39): the closed loop under each controller set
//    C_A, C_B, C_C is excited by single sines Lambda_p = A_p sin(2 pi f_p t)
//    at P midpoint frequencies of the road band, A_p = sqrt(2 G(f_p) df) (the
//    harmonic amplitude of eq 5 for the class); Gamma_i(f_p) is the RMS
//    response (wheel and body acceleration); for each candidate band eta (the
//    six-level packet nodes inside the road band),
//      theta_eta = |1 - sum_{i = A, C} 0.5 sum_{f_p in eta} Gamma_i / sum_{f_p in eta} Gamma_B|,
//    bands must satisfy eq (38) read as "three periods in a frame",
//    d_eta >= 3 / lambda; the three lowest mean theta (over A, B, C) are
//    Omega_1..3 and gamma (eq 39) is their mean; the signal with the smaller
//    gamma is measured;
// 2. training set: 150 s of each class with controller B; features (Table 1)
//    of every complete frame; mRMR picks `feature_count`; the PNN's sigma by
//    cross-validation on the training set;
// 3. testing set: 100 s of each of the nine road-controller pairs;
//    validation: the A-B-C sequence, 10 s each, with controller B.
// Every road realisation's seed is derived from `seed` and recorded.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/classify/classification_score.hpp"
#include "core/classify/road_classifier.hpp"
#include "core/scenario/scenario_config.hpp"
#include "core/scenario/controller_database.hpp"

namespace raisc {

struct ClassifierTrainingConfig {
  ScenarioConfig base;          ///< vehicle, actuator, speed, dt, controller hosm
  ControllerDatabase gains;     ///< sets A, B, C
  ClassifierModel model;        ///< rates, frame, wavelet (bands, features, PNN are filled in)
  double train_duration = 150;  ///< per class [s]
  double test_duration = 100;   ///< per road-controller pair [s]
  double validation_segment = 10;  ///< per class of the A-B-C run [s]
  int excitation_frequencies = 90; ///< P of eq (36)
  double excitation_duration = 4;  ///< per sine run [s] (first half settles)
  int feature_count = 4;
  int mrmr_bins = 5;
  /// insensitive (Cs-1: time + the 3 insensitive bands), all (Cs-2: time +
  /// every candidate band), time (Cs-3: time domain only).
  std::string feature_case = "insensitive";
  std::string force_signal;     ///< "" (choose by gamma), wheel_acc or body_acc
  /// Speeds of the training records [km/h]; empty: the base speed only.
  /// Each (class, speed, controller) has a record of train_duration.
  std::vector<double> speeds;
  /// Designs of the training records: a controller type with its default
  /// gains ("passive", "skyhook", "lqr", ...) or "TYPE:SET", set SET of the
  /// controller database; empty: the middle class's set (the paper's C_B).
  std::vector<std::string> controllers;
  /// > 0: the features are scaled to this speed [km/h] (ClassifierModel::
  /// speed_reference); 0: not scaled.
  double speed_reference = 0.0;
  std::uint64_t seed = 1;
  int threads = 0;
  // Not keys: the training's closed-loop runs spread over these MPI ranks
  // (every rank then trains the same model; nullptr: this process), and
  // where that work went.
  const Ranks* ranks = nullptr;
  LoadReport* load = nullptr;
  /// Called after every closed-loop run (runs done, runs in all), from one
  /// thread at a time; may be empty.
  std::function<void(std::size_t, std::size_t)> progress;

  /// First rule broken by the training options (durations, feature count and
  /// case, signal, threads, the model's rates and frames), "" if none. Each
  /// message names the flag of train-classifier and, in brackets, the key of
  /// a study's classifier: section.
  std::string validate() const;
};

struct InsensitiveIndexRow {
  std::string signal, road, node;
  double f_lo, f_hi, theta;
  bool admissible;  ///< eq (38)
};

struct DatasetScore {
  std::string name;  ///< e.g. "A-B" (road-controller) or "all" or "validation"
  ClassificationScore score;
  std::vector<int> truth, predicted;
  std::vector<std::vector<double>> probabilities;
  std::vector<double> times;
};

struct ClassifierTrainingReport {
  std::vector<InsensitiveIndexRow> index;
  double gamma_wheel = 0, gamma_body = 0;
  std::vector<std::string> bands;
  std::vector<std::string> selected_features;
  double cv_accuracy = 0;
  std::vector<DatasetScore> tests;  ///< the nine pairs, then "all"
  DatasetScore validation;
  std::vector<RocPoint> roc;        ///< on the whole testing set
  std::vector<std::pair<std::string, std::uint64_t>> seeds;  ///< dataset -> road seed
  double train_seconds = 0;
};

/// Throws ConfigError for invalid configuration (missing gain sets, ...).
ClassifierModel train_road_classifier(const ClassifierTrainingConfig& cfg, ClassifierTrainingReport& report);

/// The classifier-rate accelerometers (and true class per sample) of one
/// closed-loop run.
struct CapturedSignal {
  ClassifierInput in;      ///< both accelerometers at the model rate, the run's speed
  std::vector<char> label; ///< the road's class at each sample
  double rate = 0;
  bool constraints_ok = false;   ///< the run met the stroke, force and S_c limits
  double max_tire_load_ratio = 0;  ///< the run's max S_c [-]
  std::string failure;           ///< capture_signals: why there is no signal (a bad configuration, a diverged run); "" if none
};
/// Throws ConfigError for a bad configuration or a diverged run.
CapturedSignal capture_signal(const ScenarioConfig& cfg, const ClassifierModel& m);
/// capture_signal of each configuration, together in simulator lanes
/// (closed_loop.hpp: the same signals, bit for bit); a run that cannot
/// give its signal says why in its `failure` instead of throwing. Every
/// run's road is tabulated at once: see classifier_lane_group for a size.
std::vector<CapturedSignal> capture_signals(const std::vector<ScenarioConfig>& cfgs, const ClassifierModel& m);
/// How many runs of `steps` plant steps share a lane group: the lane width,
/// fewer when their road tables (2 steps + 3 doubles each) would pass 2^25
/// doubles (256 MB); 1 (a run alone, no table) for a run above it.
std::size_t classifier_lane_group(long steps);

/// The rules on a list of speeds (each in (0, 300] km/h) and of designs
/// (a controller type or TYPE:SET), "" when they hold; the messages name
/// the flags and keys `speeds` and `controllers` of training and grid alike.
std::string speeds_rule(const std::vector<double>& speeds_kmh);
std::string designs_rule(const std::vector<std::string>& designs);

/// The scenario of one training or evaluation design: `spec` is a
/// controller type with its default parameters, or "TYPE:SET" with set SET
/// of `db` (which must hold TYPE's gains). Throws ConfigError naming spec.
ScenarioConfig with_design(const ScenarioConfig& base, const ControllerDatabase& db, const std::string& spec);

/// Frames scored against the true labels at each output instant.
DatasetScore evaluate_classifier(const ClassifierModel& m, const CapturedSignal& s, const std::string& name);

}  // namespace raisc
