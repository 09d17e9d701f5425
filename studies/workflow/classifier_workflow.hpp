#pragma once
// The train-classifier workflow (Sect 3.3, Table 3, Fig 6, Fig 9): the
// road classifier trained on closed-loop runs under the gain sets of a
// controller database, tested on the road-controller pairs and validated
// on the A-B-C run. `raisc train-classifier` and a study's
// `kind: train-classifier` stage are adapters over it and write the same
// files.
//
// Files (one writer, add_classifier_files):
//   model       the classifier model YAML (classify, RAISC)
//   scores      one row per dataset (each pair, all, validation): counts,
//               precision, recall, F-score (eq 41), macro-F1, per class
//               precision/recall/F1, then signal, bands, selected features
//   fig6a       the insensitive index (eq 36-39) of every packet node
//   roc         one-vs-rest ROC points (Fig 6b)
//   confusion   confusion counts of the testing set and the validation run
//   validation  the validation run frame by frame: truth, estimate, p_c
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config/field_registry.hpp"
#include "core/io/atomic_file.hpp"
#include "optimize/classifier/classifier_robustness.hpp"
#include "optimize/classifier/classifier_training.hpp"

namespace raisc {

/// The workflow's keys (a study's `classifier:` section; raisc
/// train-classifier's flags): frame, overlap, rate, cutoff, wavelet,
/// features, feature_case, signal, train_duration, test_duration,
/// validation_segment, seed.
void describe_classifier_training(ClassifierTrainingConfig& t, FieldRegistry& r);

struct TrainedClassifier {
  ClassifierModel model;
  ClassifierTrainingReport report;
};

/// Trains; the model's provenance is `provenance` plus the classifier
/// seed, the road seeds, the CV accuracy and the gamma of each signal.
TrainedClassifier train_classifier(const ClassifierTrainingConfig& t, YAML::Node provenance);

struct ClassifierFiles {
  std::string model, scores, fig6a, roc, confusion, validation;  ///< "" = not written
};

void add_classifier_files(AtomicFileSet& files, const ClassifierFiles& paths, const TrainedClassifier& c);

/// The robustness grid's keys (a study's `robustness:` section; raisc
/// classifier-robustness's flags): controllers, speeds, classes, duration, seed.
void describe_classifier_robustness(RobustnessGrid& g, FieldRegistry& r);

/// The models a robustness evaluation compares: the trained PNN and the
/// iso_psd model of `vehicle` with the PNN's rate, filter and frames.
std::vector<ClassifierModel> robustness_models(const ClassifierModel& pnn, const VehicleParams& vehicle);

/// The grid as CSV: method, controller, speed_kmh, road_class, road_seed,
/// status, frames, right, wrong, unknown, fraction_right (empty unless ok),
/// run_constraints_ok, run_max_tire_load_ratio (the closed-loop run's).
std::string robustness_csv(const std::vector<RobustnessCell>& cells);

/// Per method: the smallest fraction right over the A-C cells and over the
/// D-E cells against the goals (>= 0.95, >= 0.90), one line each.
std::string robustness_summary(const std::vector<RobustnessCell>& cells);

/// Two lines for the terminal: signal, bands, features, sigma, the testing
/// and validation F-scores beside the paper's.
std::string classifier_summary(const TrainedClassifier& c);

}  // namespace raisc
