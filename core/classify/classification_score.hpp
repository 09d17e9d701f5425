#pragma once
// Scoring a road classifier (paper eq 41-42 and the usual measures).
//
// Each output instant has a true class and a prediction, or -1 when the
// classifier gave no output (the first frame is not complete yet). With
// RCC = correct outputs, IRC = wrong outputs, RIN = instants without output:
//   p = RCC / (RCC + IRC),  r = RCC / (RCC + RIN),  F = 2 p r / (p + r)  (41)
// plus the confusion matrix (rows true, columns predicted, outputs only),
// per-class precision and recall, macro-F1, and one-vs-rest ROC points from
// the class probabilities.
#include <vector>

namespace raisc {

struct ClassificationScore {
  int rcc = 0, irc = 0, rin = 0;
  double precision = 0, recall = 0, f_score = 0;  ///< eq (41)
  std::vector<std::vector<int>> confusion;          ///< [true][predicted]
  std::vector<double> class_precision, class_recall, class_f1;
  double macro_f1 = 0;
};

ClassificationScore score_classification(const std::vector<int>& truth, const std::vector<int>& predicted, int classes);

struct RocPoint {
  int cls;
  double threshold, fpr, tpr;
};

/// For every class c, the points (FPR, TPR) of "predict c when p_c >=
/// threshold" over the thresholds 0, 0.05, ..., 1 (outputs only).
std::vector<RocPoint> one_vs_rest_roc(const std::vector<int>& truth, const std::vector<std::vector<double>>& probs,
                                      int classes);

}  // namespace raisc
