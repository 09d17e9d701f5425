#include "core/classify/mrmr.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace raisc {

std::vector<int> discretize_equal_frequency(const std::vector<double>& v, int bins) {
  const std::size_t n = v.size();
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<int> out(n);
  for (std::size_t r = 0; r < n; ++r) {
    int b = static_cast<int>(r * static_cast<std::size_t>(bins) / n);
    // Equal values share a bin: take the bin of the first of the run.
    if (r > 0 && v[idx[r]] == v[idx[r - 1]]) b = out[idx[r - 1]];
    out[idx[r]] = b;
  }
  return out;
}

double mutual_information(const std::vector<int>& a, const std::vector<int>& b) {
  std::map<std::pair<int, int>, double> pab;
  std::map<int, double> pa, pb;
  const double n = static_cast<double>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    pab[{a[i], b[i]}] += 1.0 / n;
    pa[a[i]] += 1.0 / n;
    pb[b[i]] += 1.0 / n;
  }
  double mi = 0.0;
  for (const auto& [k, p] : pab) mi += p * std::log(p / (pa[k.first] * pb[k.second]));
  return std::max(0.0, mi);
}

std::vector<int> mrmr_select(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int count,
                             int bins) {
  if (x.empty()) return {};
  const int m = static_cast<int>(x[0].size());
  std::vector<std::vector<int>> d(static_cast<std::size_t>(m));
  for (int f = 0; f < m; ++f) {
    std::vector<double> col;
    for (const auto& row : x) col.push_back(row[static_cast<std::size_t>(f)]);
    d[static_cast<std::size_t>(f)] = discretize_equal_frequency(col, bins);
  }
  std::vector<double> relevance(static_cast<std::size_t>(m));
  for (int f = 0; f < m; ++f) relevance[static_cast<std::size_t>(f)] = mutual_information(d[static_cast<std::size_t>(f)], labels);
  std::vector<int> selected;
  std::vector<double> redundancy(static_cast<std::size_t>(m), 0.0);
  while (static_cast<int>(selected.size()) < std::min(count, m)) {
    int best = -1;
    double best_score = -1e300;
    for (int f = 0; f < m; ++f) {
      if (std::find(selected.begin(), selected.end(), f) != selected.end()) continue;
      const double red = selected.empty() ? 0.0 : redundancy[static_cast<std::size_t>(f)] / selected.size();
      const double score = relevance[static_cast<std::size_t>(f)] - red;
      if (score > best_score + 1e-12) {
        best_score = score;
        best = f;
      }
    }
    selected.push_back(best);
    for (int f = 0; f < m; ++f)
      redundancy[static_cast<std::size_t>(f)] += mutual_information(d[static_cast<std::size_t>(f)], d[static_cast<std::size_t>(best)]);
  }
  return selected;
}

}  // namespace raisc
