#pragma once
// Second-order IIR section (direct form II transposed) and the bilinear
// transform of an analog second-order section.
#include <complex>

namespace raisc {

/// Analog section (b0 s^2 + b1 s + b2) / (a0 s^2 + a1 s + a2).
struct AnalogSection {
  double b0, b1, b2, a0, a1, a2;
  std::complex<double> response(double f_hz) const;
};

class Biquad {
 public:
  Biquad() = default;
  /// Bilinear transform (s = 2 fs (z-1)/(z+1)) at sample rate fs [Hz].
  static Biquad bilinear(const AnalogSection& a, double fs);

  double step(double x) { return step(x, z1_, z2_); }
  /// The same step on a state held elsewhere (T: double or simd::Vec, one
  /// filter per lane with these coefficients).
  template <class T>
  [[gnu::always_inline]] T step(T x, T& z1, T& z2) const {
    const T y = b0_ * x + z1;
    z1 = b1_ * x - a1_ * y + z2;
    z2 = b2_ * x - a2_ * y;
    return y;
  }
  void reset() { z1_ = z2_ = 0.0; }

 private:
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  double z1_ = 0, z2_ = 0;
};

}  // namespace raisc
