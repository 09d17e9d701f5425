#pragma once
// ISO 2631-1 frequency weighting Wk (vertical whole-body vibration), as the
// product of four analog sections (docs/derivations.md "Comfort weighting"):
//   band limit   high-pass f1 = 0.4 Hz, low-pass f2 = 100 Hz, Q1 = Q2 = 1/sqrt 2
//   transition   (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), f3 = f4 = 12.5 Hz, Q4 = 0.63
//   upward step  (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2) * (w5/w6)^2,
//                f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91
// Table values: |Wk| ~ 0.482 at 1 Hz, 1.054 at 6.3 Hz, 0.405 at 31.5 Hz.
#include <array>
#include <complex>

#include "core/signal/biquad.hpp"

namespace raisc {

/// The four analog sections of Wk.
std::array<AnalogSection, 4> wk_sections();

/// |Wk(j 2 pi f)| of the analog weighting.
double wk_gain(double f_hz);

/// Streaming Wk filter at a fixed sample rate (bilinear transform of each
/// section; at the simulator's rates, >= 1 kHz, the warping of the 100 Hz
/// band edge is below 3 % and below 0.1 % under 20 Hz).
class WkFilter {
 public:
  explicit WkFilter(double sample_rate_hz);
  double step(double x) {
    for (auto& s : s_) x = s.step(x);
    return x;
  }
  /// The four sections, for a filter per lane (step(x, z1, z2)).
  const std::array<Biquad, 4>& sections() const { return s_; }

 private:
  std::array<Biquad, 4> s_;
};

}  // namespace raisc
