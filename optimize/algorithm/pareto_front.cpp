#include "optimize/algorithm/pareto_front.hpp"

#include <algorithm>
#include <stdexcept>

#include "optimize/algorithm/pagmo_calls.hpp"

namespace raisc {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) throw std::invalid_argument("dominates: points of different sizes");
  return pagmo_calls().pareto_dominance(a, b);
}

std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& points) {
  if (points.empty()) return {};
  if (points.size() == 1) return {0};
  // Two objectives: pagmo's O(N log N) front; more: its fast non-dominated sorting.
  std::vector<std::size_t> idx = pagmo_calls().first_front(points);
  std::sort(idx.begin(), idx.end());
  std::vector<std::size_t> out;
  for (std::size_t i : idx)
    if (std::none_of(out.begin(), out.end(), [&](std::size_t j) { return points[j] == points[i]; })) out.push_back(i);
  return out;
}

double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference) {
  std::vector<std::vector<double>> inside;
  for (const auto& p : points) {
    if (p.size() != reference.size()) throw std::invalid_argument("hypervolume: point and reference of different sizes");
    bool better = true;
    for (std::size_t i = 0; i < p.size(); ++i) better = better && p[i] < reference[i];
    if (better) inside.push_back(p);
  }
  if (inside.empty()) return 0.0;
  if (reference.size() == 1) {
    double best = inside[0][0];
    for (const auto& p : inside) best = std::min(best, p[0]);
    return reference[0] - best;
  }
  return pagmo_calls().hypervolume(inside, reference);
}

}  // namespace raisc
