#include "core/road/road_signal.hpp"

#include <algorithm>
#include <cmath>

namespace raisc {

double RoadSignal::at(double t) const {
  const std::size_t n = x.size();
  if (n == 0) return 0.0;
  if (n == 1) return x[0];
  const double u = std::clamp(t / dt, 0.0, static_cast<double>(n - 1));
  std::size_t i = static_cast<std::size_t>(u);
  if (i >= n - 1) i = n - 2;
  const double s = u - static_cast<double>(i);
  const double p0 = i > 0 ? x[i - 1] : 2.0 * x[i] - x[i + 1];
  const double p1 = x[i];
  const double p2 = x[i + 1];
  const double p3 = i + 2 < n ? x[i + 2] : 2.0 * x[i + 1] - x[i];
  // Catmull-Rom spline through p1 (s = 0) and p2 (s = 1).
  return p1 + 0.5 * s * ((p2 - p0) + s * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) +
                                          s * (3.0 * (p1 - p2) + p3 - p0)));
}

char RoadSignal::label_at(double t) const {
  if (label.empty()) return '?';
  const double u = std::clamp(t / dt, 0.0, static_cast<double>(label.size() - 1));
  return label[static_cast<std::size_t>(std::lround(u))];
}

}  // namespace raisc
