#include "core/stats/sample_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/students_t.hpp>

namespace raisc {

double student_t975(int dof) {
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), 0.975);
}

SampleSummary summarize(const std::vector<double>& x) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  SampleSummary s{static_cast<int>(x.size()), nan, nan, nan, nan, nan};
  if (x.empty()) return s;
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  if (s.n >= 2) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(ss / (s.n - 1));
    s.ci95_half = student_t975(s.n - 1) * s.stddev / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

}  // namespace raisc
