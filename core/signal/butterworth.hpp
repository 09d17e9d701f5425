#pragma once
// Butterworth low-pass as a cascade of second-order sections (bilinear
// transform with the cut-off pre-warped), the classifier's anti-alias
// filter (Table 3: 50 Hz).
#include <vector>

#include "core/signal/biquad.hpp"

namespace raisc {

class ButterworthLowpass {
 public:
  /// order even, 2..12; 0 < cutoff < sample_rate / 2. Throws ConfigError.
  ButterworthLowpass(int order, double cutoff_hz, double sample_rate_hz);
  double step(double x) {
    for (auto& s : s_) x = s.step(x);
    return x;
  }
  void reset() {
    for (auto& s : s_) s.reset();
  }
  /// Filters a whole signal from rest.
  std::vector<double> filter(const std::vector<double>& x);

 private:
  std::vector<Biquad> s_;
};

/// |H(f)|^2 of ButterworthLowpass(order, cutoff_hz, sample_rate_hz) at f [Hz]:
/// the bilinear transform with pre-warping maps the analog Butterworth onto
/// 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2 order)) exactly.
double butterworth_gain_squared(int order, double cutoff_hz, double sample_rate_hz, double f);

/// x sampled at fs_in, linearly interpolated at t = k / fs_out for
/// k = 0 .. floor(duration * fs_out).
std::vector<double> resample_linear(const std::vector<double>& x, double fs_in, double fs_out);

}  // namespace raisc
