#include "core/classify/pnn.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/config/config_error.hpp"

namespace raisc {

Pnn Pnn::train(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int classes, double sigma) {
  if (x.empty() || x.size() != labels.size()) throw ConfigError("PNN: needs one label per training pattern");
  if (!(sigma > 0)) throw ConfigError("PNN: sigma must be > 0");
  const std::size_t m = x[0].size();
  Pnn p;
  p.classes = classes;
  p.sigma = sigma;
  p.mean.assign(m, 0.0);
  p.stddev.assign(m, 0.0);
  for (const auto& r : x) {
    if (r.size() != m) throw ConfigError("PNN: training vectors of different lengths");
    for (std::size_t j = 0; j < m; ++j) p.mean[j] += r[j];
  }
  for (auto& v : p.mean) v /= static_cast<double>(x.size());
  for (const auto& r : x)
    for (std::size_t j = 0; j < m; ++j) p.stddev[j] += (r[j] - p.mean[j]) * (r[j] - p.mean[j]);
  for (auto& v : p.stddev) v = std::sqrt(v / static_cast<double>(x.size()));
  for (auto& v : p.stddev)
    if (!(v > 0)) v = 1.0;  // a constant feature carries no information
  for (const auto& r : x) {
    std::vector<double> z(m);
    for (std::size_t j = 0; j < m; ++j) z[j] = (r[j] - p.mean[j]) / p.stddev[j];
    p.patterns.push_back(z);
  }
  p.labels = labels;
  return p;
}

std::string Pnn::validate() const {
  if (!(std::isfinite(sigma) && sigma > 0)) return "pnn.sigma: must be a finite number > 0";
  if (classes < 1) return "classes: the model needs at least one class";
  const std::size_t m = mean.size();
  if (m == 0) return "pnn.mean: the network has no features";
  if (stddev.size() != m)
    return "pnn.stddev: " + std::to_string(stddev.size()) + " values, but pnn.mean has " + std::to_string(m);
  for (std::size_t j = 0; j < m; ++j) {
    if (!std::isfinite(mean[j])) return "pnn.mean[" + std::to_string(j) + "]: must be finite";
    if (!(std::isfinite(stddev[j]) && stddev[j] > 0)) return "pnn.stddev[" + std::to_string(j) + "]: must be finite and > 0";
  }
  if (patterns.empty()) return "pnn.patterns: the network has no patterns";
  if (labels.size() != patterns.size())
    return "pnn.labels: " + std::to_string(labels.size()) + " labels for " + std::to_string(patterns.size()) + " patterns";
  std::vector<int> per_class(static_cast<std::size_t>(classes), 0);
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    if (patterns[i].size() != m)
      return "pnn.patterns[" + std::to_string(i) + "]: " + std::to_string(patterns[i].size()) + " values, expected " +
             std::to_string(m) + " (one per selected feature)";
    for (double v : patterns[i])
      if (!std::isfinite(v)) return "pnn.patterns[" + std::to_string(i) + "]: values must be finite";
    if (labels[i] < 0 || labels[i] >= classes)
      return "pnn.labels[" + std::to_string(i) + "] = " + std::to_string(labels[i]) + ": must lie in [0, " +
             std::to_string(classes - 1) + "] (one of the model's classes)";
    ++per_class[static_cast<std::size_t>(labels[i])];
  }
  for (int c = 0; c < classes; ++c)
    if (per_class[static_cast<std::size_t>(c)] == 0)
      return "pnn.labels: class " + std::to_string(c) + " has no training pattern";
  return {};
}

std::vector<double> Pnn::probabilities(const std::vector<double>& x) const {
  const std::size_t m = mean.size();
  if (x.size() != m)
    throw std::invalid_argument("PNN: " + std::to_string(x.size()) + " features given, the network has " + std::to_string(m));
  std::vector<double> z(m);
  for (std::size_t j = 0; j < m; ++j) z[j] = (x[j] - mean[j]) / stddev[j];
  // Log-sum-exp per class for numerical safety far from every pattern.
  std::vector<double> best(static_cast<std::size_t>(classes), -1e300);
  std::vector<double> d2(patterns.size());
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    double s = 0;
    for (std::size_t j = 0; j < m; ++j) s += (z[j] - patterns[i][j]) * (z[j] - patterns[i][j]);
    d2[i] = -s / (2.0 * sigma * sigma);
    best[static_cast<std::size_t>(labels[i])] = std::max(best[static_cast<std::size_t>(labels[i])], d2[i]);
  }
  std::vector<double> logs(static_cast<std::size_t>(classes), 0.0), count(static_cast<std::size_t>(classes), 0.0);
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    const auto c = static_cast<std::size_t>(labels[i]);
    logs[c] += std::exp(d2[i] - best[c]);
    count[c] += 1.0;
  }
  double top = -1e300;
  std::vector<double> lp(static_cast<std::size_t>(classes), -1e300);
  for (std::size_t c = 0; c < lp.size(); ++c)
    if (count[c] > 0) {
      lp[c] = best[c] + std::log(logs[c] / count[c]);
      top = std::max(top, lp[c]);
    }
  std::vector<double> p(lp.size(), 0.0);
  double sum = 0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    p[c] = count[c] > 0 ? std::exp(lp[c] - top) : 0.0;
    sum += p[c];
  }
  for (auto& v : p) v /= sum;
  return p;
}

int Pnn::classify(const std::vector<double>& x) const {
  const auto p = probabilities(x);
  return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
}

double choose_pnn_sigma(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int classes,
                        int folds, double* cv_accuracy) {
  std::vector<int> fold(x.size());
  std::vector<int> seen(static_cast<std::size_t>(classes), 0);
  for (std::size_t i = 0; i < x.size(); ++i) fold[i] = seen[static_cast<std::size_t>(labels[i])]++ % folds;
  double best_sigma = 1.0, best_acc = -1.0;
  for (int g = 0; g <= 30; ++g) {
    const double sigma = std::pow(10.0, -2.0 + 3.0 * g / 30.0);
    int correct = 0;
    for (int f = 0; f < folds; ++f) {
      std::vector<std::vector<double>> tx;
      std::vector<int> tl;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (fold[i] != f) {
          tx.push_back(x[i]);
          tl.push_back(labels[i]);
        }
      if (tx.empty()) continue;
      const Pnn p = Pnn::train(tx, tl, classes, sigma);
      for (std::size_t i = 0; i < x.size(); ++i)
        if (fold[i] == f) correct += p.classify(x[i]) == labels[i];
    }
    const double acc = static_cast<double>(correct) / static_cast<double>(x.size());
    if (acc >= best_acc) {
      best_acc = acc;
      best_sigma = sigma;
    }
  }
  if (cv_accuracy) *cv_accuracy = best_acc;
  return best_sigma;
}

}  // namespace raisc
