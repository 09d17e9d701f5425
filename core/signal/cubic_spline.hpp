#pragma once
// Natural cubic spline through samples (t_i, y_i), t strictly increasing:
// piecewise cubic, C2, second derivative zero at both ends. Interpolation
// error O(h^4) inside the record for a smooth signal (de Boor, "A
// Practical Guide to Splines", ch. IV), against O(h^2) for straight lines:
// sampled inputs read between their samples, so that a record at 500 Hz and
// one at 10 kHz describe the same input (docs/actuator_fit.md).
#include <cstddef>
#include <vector>

namespace raisc {

class CubicSpline {
 public:
  CubicSpline() = default;
  /// Needs t.size() == y.size() >= 2 and t strictly increasing (the caller
  /// checks; a bench record is checked when read).
  CubicSpline(const std::vector<double>& t, const std::vector<double>& y);
  /// Value at t in [t_i, t_{i+1}] (interval i given: no search).
  double at(std::size_t i, double t) const;
  /// A root of the spline inside (t_i, t_{i+1}) when y_i and y_{i+1} have
  /// opposite signs (bisection to the last bit of t); t_i otherwise.
  double root_in(std::size_t i) const;
  std::size_t size() const { return t_.size(); }

 private:
  std::vector<double> t_, y_, m_;  ///< knots, values, second derivatives
};

}  // namespace raisc
