#include "core/signal/biquad.hpp"

#include <numbers>

namespace raisc {

std::complex<double> AnalogSection::response(double f_hz) const {
  const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f_hz);
  return (b0 * s * s + b1 * s + b2) / (a0 * s * s + a1 * s + a2);
}

Biquad Biquad::bilinear(const AnalogSection& a, double fs) {
  const double k = 2.0 * fs;
  const double k2 = k * k;
  const double d0 = a.a0 * k2 + a.a1 * k + a.a2;
  Biquad q;
  q.b0_ = (a.b0 * k2 + a.b1 * k + a.b2) / d0;
  q.b1_ = (2.0 * a.b2 - 2.0 * a.b0 * k2) / d0;
  q.b2_ = (a.b0 * k2 - a.b1 * k + a.b2) / d0;
  q.a1_ = (2.0 * a.a2 - 2.0 * a.a0 * k2) / d0;
  q.a2_ = (a.a0 * k2 - a.a1 * k + a.a2) / d0;
  return q;
}

}  // namespace raisc
