#include "core/signal/cubic_spline.hpp"

#include <cmath>

namespace raisc {

CubicSpline::CubicSpline(const std::vector<double>& t, const std::vector<double>& y) : t_(t), y_(y), m_(t.size(), 0.0) {
  const std::size_t n = t.size();
  if (n < 3) return;  // two points: a straight line (m = 0)
  // Tridiagonal system for the interior second derivatives (Thomas
  // algorithm): h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (d_i - d_{i-1}).
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
}

double CubicSpline::at(std::size_t i, double t) const {
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  return a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

double CubicSpline::root_in(std::size_t i) const {
  double lo = t_[i], hi = t_[i + 1];
  double ylo = y_[i];
  if (!(ylo * y_[i + 1] < 0.0)) return lo;
  for (int it = 0; it < 200; ++it) {  // to the last bit of t (at most ~60 halvings)
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double ym = at(i, mid);
    if (ym == 0.0) return mid;
    if ((ym < 0.0) == (ylo < 0.0)) lo = mid, ylo = ym;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace raisc
