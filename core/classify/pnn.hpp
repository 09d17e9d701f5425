#pragma once
// Probabilistic neural network (Specht; the paper's eq 40): a Parzen-window
// classifier. Features are z-scored with the training mean and standard
// deviation; the class score is the mean Gaussian kernel over that class's
// training patterns,
//   s_c(x) = (1/n_c) sum_{i in c} exp(-|x - x_i|^2 / (2 sigma^2)),
// the probabilities are s_c / sum s, and the class is the arg-max. (Eq 40's
// exp((I_i - 1)/sigma^2) is the same kernel written for normalised vectors,
// I_i = x . x_i.)
#include <string>
#include <vector>

namespace raisc {

struct Pnn {
  std::vector<double> mean, stddev;            ///< normalisation, per feature
  std::vector<std::vector<double>> patterns;   ///< normalised training vectors
  std::vector<int> labels;                     ///< 0..classes-1
  int classes = 0;
  double sigma = 1.0;

  /// Stores the normalised patterns. Throws ConfigError on empty or ragged input.
  static Pnn train(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int classes, double sigma);
  /// First inconsistency of a loaded network ("" if none): sigma finite and
  /// > 0; mean, stddev and every pattern of one length; finite values,
  /// stddev > 0; labels in [0, classes) with at least one pattern per class.
  std::string validate() const;
  /// x has mean.size() features (std::invalid_argument otherwise).
  std::vector<double> probabilities(const std::vector<double>& x) const;
  int classify(const std::vector<double>& x) const;
};

/// Sigma by stratified k-fold cross-validation on the training set
/// (pattern i is in fold (rank of i within its class) mod k), maximising
/// accuracy over a log grid 10^[-2, 1] of 31 values; ties take the larger
/// sigma. Returns the chosen sigma and writes the CV accuracy.
double choose_pnn_sigma(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int classes,
                        int folds = 5, double* cv_accuracy = nullptr);

}  // namespace raisc
