#pragma once
// ISO 2631-1 frequency weightings (docs/derivations.md "Comfort weighting"),
// each a product of analog sections:
//
// Wk (vertical whole-body vibration), four sections:
//   band limit   high-pass f1 = 0.4 Hz, low-pass f2 = 100 Hz, Q1 = Q2 = 1/sqrt 2
//   transition   (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), f3 = f4 = 12.5 Hz, Q4 = 0.63
//   upward step  (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2) * (w5/w6)^2,
//                f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91
// Table values: |Wk| ~ 0.482 at 1 Hz, 1.054 at 6.3 Hz, 0.405 at 31.5 Hz.
//
// We (rotational vibration on the seat, ISO 2631-1 Table 3), three sections:
//   the same band limit, and the transition with f3 = f4 = 1 Hz, Q4 = 0.63
//   (no upward step). |We| ~ 1 below 1 Hz, falling as 1/f above (0.159 at 6.3 Hz).
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>

#include "core/signal/biquad.hpp"

namespace raisc {

/// The four analog sections of Wk.
std::array<AnalogSection, 4> wk_sections();
/// The three analog sections of We.
std::array<AnalogSection, 3> we_sections();

/// |Wk(j 2 pi f)| and |We(j 2 pi f)| of the analog weightings.
double wk_gain(double f_hz);
double we_gain(double f_hz);

/// ISO 2631-1's multiplying factors for rotational vibration on a seat
/// (comfort, seated person): r_x = 0.63 m/rad (roll), r_y = 0.40 m/rad (pitch).
inline constexpr double kIsoRollFactor = 0.63, kIsoPitchFactor = 0.40;

/// The vibration total value of a seat's vertical and rotational axes
/// (ISO 2631-1 eq 9's root sum of squares, k_z = 1): awz the Wk-weighted
/// RMS vertical acceleration [m/s^2], aw_pitch and aw_roll the We-weighted
/// RMS rotational accelerations [rad/s^2]. The car has no surge or sway
/// dynamics, so the x and y terms are absent.
inline double vibration_total_value(double awz, double aw_pitch, double aw_roll) {
  const double p = kIsoPitchFactor * aw_pitch, r = kIsoRollFactor * aw_roll;
  return std::sqrt(awz * awz + p * p + r * r);
}

/// Streaming weighting filter of N sections at a fixed sample rate (bilinear
/// transform of each section; at the simulator's rates, >= 1 kHz, the
/// warping of the 100 Hz band edge is below 3 % and below 0.1 % under 20 Hz).
template <std::size_t N>
class WeightingFilter {
 public:
  WeightingFilter(const std::array<AnalogSection, N>& a, double sample_rate_hz) {
    for (std::size_t i = 0; i < N; ++i) s_[i] = Biquad::bilinear(a[i], sample_rate_hz);
  }
  double step(double x) {
    for (auto& s : s_) x = s.step(x);
    return x;
  }
  /// The sections, for a filter per lane (step(x, z1, z2)).
  const std::array<Biquad, N>& sections() const { return s_; }

 private:
  std::array<Biquad, N> s_;
};

struct WkFilter : WeightingFilter<4> {
  explicit WkFilter(double sample_rate_hz) : WeightingFilter<4>(wk_sections(), sample_rate_hz) {}
};
struct WeFilter : WeightingFilter<3> {
  explicit WeFilter(double sample_rate_hz) : WeightingFilter<3>(we_sections(), sample_rate_hz) {}
};

}  // namespace raisc
