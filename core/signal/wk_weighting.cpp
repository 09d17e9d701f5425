#include "core/signal/wk_weighting.hpp"

#include <cmath>
#include <numbers>

namespace raisc {

std::array<AnalogSection, 4> wk_sections() {
  const double two_pi = 2.0 * std::numbers::pi;
  const double w1 = two_pi * 0.4, w2 = two_pi * 100.0, q1 = 1.0 / std::sqrt(2.0);
  const double w3 = two_pi * 12.5, w4 = two_pi * 12.5, q4 = 0.63;
  const double w5 = two_pi * 2.37, q5 = 0.91, w6 = two_pi * 3.35, q6 = 0.91;
  return {{
      {1.0, 0.0, 0.0, 1.0, w1 / q1, w1 * w1},            // high-pass
      {0.0, 0.0, w2 * w2, 1.0, w2 / q1, w2 * w2},        // low-pass
      {0.0, 1.0 / w3, 1.0, 1.0 / (w4 * w4), 1.0 / (q4 * w4), 1.0},  // a-v transition
      {(w5 * w5) / (w6 * w6) / (w5 * w5), (w5 * w5) / (w6 * w6) / (q5 * w5), (w5 * w5) / (w6 * w6),
       1.0 / (w6 * w6), 1.0 / (q6 * w6), 1.0},           // upward step
  }};
}

double wk_gain(double f_hz) {
  std::complex<double> h = 1.0;
  for (const auto& s : wk_sections()) h *= s.response(f_hz);
  return std::abs(h);
}

WkFilter::WkFilter(double fs) {
  const auto a = wk_sections();
  for (std::size_t i = 0; i < a.size(); ++i) s_[i] = Biquad::bilinear(a[i], fs);
}

}  // namespace raisc
