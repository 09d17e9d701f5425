#include "core/signal/wk_weighting.hpp"

#include <cmath>
#include <numbers>

namespace raisc {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// The band limit of every ISO 2631-1 weighting: high-pass 0.4 Hz, low-pass 100 Hz.
std::array<AnalogSection, 2> band_limit() {
  const double w1 = kTwoPi * 0.4, w2 = kTwoPi * 100.0, q1 = 1.0 / std::sqrt(2.0);
  return {{
      {1.0, 0.0, 0.0, 1.0, w1 / q1, w1 * w1},      // high-pass
      {0.0, 0.0, w2 * w2, 1.0, w2 / q1, w2 * w2},  // low-pass
  }};
}
/// The a-v transition (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2).
AnalogSection transition(double f3, double f4, double q4) {
  const double w3 = kTwoPi * f3, w4 = kTwoPi * f4;
  return {0.0, 1.0 / w3, 1.0, 1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0};
}
template <std::size_t N>
double gain(const std::array<AnalogSection, N>& sections, double f_hz) {
  std::complex<double> h = 1.0;
  for (const auto& s : sections) h *= s.response(f_hz);
  return std::abs(h);
}
}  // namespace

std::array<AnalogSection, 4> wk_sections() {
  const auto band = band_limit();
  const double w5 = kTwoPi * 2.37, q5 = 0.91, w6 = kTwoPi * 3.35, q6 = 0.91;
  return {{
      band[0],
      band[1],
      transition(12.5, 12.5, 0.63),
      {(w5 * w5) / (w6 * w6) / (w5 * w5), (w5 * w5) / (w6 * w6) / (q5 * w5), (w5 * w5) / (w6 * w6),
       1.0 / (w6 * w6), 1.0 / (q6 * w6), 1.0},  // upward step
  }};
}

std::array<AnalogSection, 3> we_sections() {
  const auto band = band_limit();
  return {{band[0], band[1], transition(1.0, 1.0, 0.63)}};
}

double wk_gain(double f_hz) { return gain(wk_sections(), f_hz); }
double we_gain(double f_hz) { return gain(we_sections(), f_hz); }

}  // namespace raisc
