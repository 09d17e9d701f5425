#include "core/classify/classification_score.hpp"

namespace raisc {

ClassificationScore score_classification(const std::vector<int>& truth, const std::vector<int>& pred, int classes) {
  ClassificationScore s;
  const auto K = static_cast<std::size_t>(classes);
  s.confusion.assign(K, std::vector<int>(K, 0));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (pred[i] < 0) {
      ++s.rin;
      continue;
    }
    if (pred[i] == truth[i]) ++s.rcc;
    else ++s.irc;
    s.confusion[static_cast<std::size_t>(truth[i])][static_cast<std::size_t>(pred[i])]++;
  }
  s.precision = s.rcc + s.irc > 0 ? double(s.rcc) / (s.rcc + s.irc) : 0.0;
  s.recall = s.rcc + s.rin > 0 ? double(s.rcc) / (s.rcc + s.rin) : 0.0;
  s.f_score = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  s.class_precision.assign(K, 0.0);
  s.class_recall.assign(K, 0.0);
  s.class_f1.assign(K, 0.0);
  int present = 0;
  for (std::size_t c = 0; c < K; ++c) {
    int tp = s.confusion[c][c], col = 0, row = 0;
    for (std::size_t j = 0; j < K; ++j) {
      col += s.confusion[j][c];
      row += s.confusion[c][j];
    }
    s.class_precision[c] = col ? double(tp) / col : 0.0;
    s.class_recall[c] = row ? double(tp) / row : 0.0;
    const double p = s.class_precision[c], r = s.class_recall[c];
    s.class_f1[c] = p + r > 0 ? 2 * p * r / (p + r) : 0.0;
    if (row + col > 0) {  // a class neither present nor named does not count
      s.macro_f1 += s.class_f1[c];
      ++present;
    }
  }
  if (present > 0) s.macro_f1 /= present;
  return s;
}

std::vector<RocPoint> one_vs_rest_roc(const std::vector<int>& truth, const std::vector<std::vector<double>>& probs,
                                      int classes) {
  std::vector<RocPoint> out;
  for (int c = 0; c < classes; ++c)
    for (int k = 0; k <= 20; ++k) {
      const double th = 0.05 * k;
      int tp = 0, fp = 0, pos = 0, neg = 0;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        if (probs[i].empty()) continue;
        const bool is = truth[i] == c;
        const bool say = probs[i][static_cast<std::size_t>(c)] >= th;
        pos += is;
        neg += !is;
        tp += is && say;
        fp += !is && say;
      }
      out.push_back({c, th, neg ? double(fp) / neg : 0.0, pos ? double(tp) / pos : 0.0});
    }
  return out;
}

}  // namespace raisc
