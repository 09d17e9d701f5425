#include "core/signal/butterworth.hpp"

#include <cmath>
#include <numbers>

#include "core/config/config_error.hpp"

namespace raisc {

ButterworthLowpass::ButterworthLowpass(int order, double fc, double fs) {
  if (order < 2 || order > 12 || order % 2 != 0)
    throw ConfigError("filter order " + std::to_string(order) + ": must be even, 2..12");
  if (!(fc > 0 && fc < 0.5 * fs))
    throw ConfigError("filter cut-off " + std::to_string(fc) + " Hz: must lie in (0, " + std::to_string(0.5 * fs) +
                      ") Hz for a sample rate of " + std::to_string(fs) + " Hz");
  // Pre-warped analog cut-off so the digital -3 dB point is at fc.
  const double wc = 2.0 * fs * std::tan(std::numbers::pi * fc / fs);
  for (int k = 0; k < order / 2; ++k) {
    const double theta = std::numbers::pi * (2.0 * k + 1.0) / (2.0 * order);
    const double q = 1.0 / (2.0 * std::sin(theta));
    s_.push_back(Biquad::bilinear({0.0, 0.0, wc * wc, 1.0, wc / q, wc * wc}, fs));
  }
}

std::vector<double> ButterworthLowpass::filter(const std::vector<double>& x) {
  reset();
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = step(x[i]);
  return y;
}

double butterworth_gain_squared(int order, double fc, double fs, double f) {
  const double r = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
  return 1.0 / (1.0 + std::pow(r * r, order));
}

std::vector<double> resample_linear(const std::vector<double>& x, double fs_in, double fs_out) {
  if (x.empty()) return {};
  const double duration = static_cast<double>(x.size() - 1) / fs_in;
  const std::size_t n = static_cast<std::size_t>(std::floor(duration * fs_out + 1e-9)) + 1;
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) * fs_in / fs_out;
    const std::size_t i = std::min(static_cast<std::size_t>(u), x.size() - 1);
    const double w = u - static_cast<double>(i);
    y[k] = i + 1 < x.size() ? x[i] + w * (x[i + 1] - x[i]) : x[i];
  }
  return y;
}

}  // namespace raisc
