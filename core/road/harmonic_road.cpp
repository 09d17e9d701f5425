#include "core/road/harmonic_road.hpp"

#include <cmath>
#include <numbers>

#include "core/road/iso8608.hpp"

namespace raisc {

std::vector<Harmonic> iso8608_harmonics(const HarmonicRoadSpec& s, Rng& rng) {
  std::vector<Harmonic> out(static_cast<std::size_t>(s.harmonics));
  const double df = (s.f_max - s.f_min) / s.harmonics;
  for (int k = 0; k < s.harmonics; ++k) {
    Harmonic& h = out[static_cast<std::size_t>(k)];
    h.frequency = s.f_min + (k + 0.5) * df;
    h.amplitude = std::sqrt(2.0 * iso8608_temporal_psd(s.gq0, h.frequency, s.speed, s.waviness) * df);
    h.phase = 2.0 * std::numbers::pi * rng.uniform();
  }
  return out;
}

std::vector<double> synthesize_harmonics(const std::vector<Harmonic>& h, double dt, std::size_t n) {
  constexpr std::size_t kResync = 1024;
  const std::size_t m = h.size();
  std::vector<double> out(n, 0.0);
  std::vector<double> re(m), im(m), rr(m), ri(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double w = 2.0 * std::numbers::pi * h[k].frequency * dt;
    rr[k] = std::cos(w);
    ri[k] = std::sin(w);
  }
  for (std::size_t start = 0; start < n; start += kResync) {
    for (std::size_t k = 0; k < m; ++k) {
      const double arg = 2.0 * std::numbers::pi * h[k].frequency * dt * static_cast<double>(start) +
                         h[k].phase;
      re[k] = h[k].amplitude * std::cos(arg);
      im[k] = h[k].amplitude * std::sin(arg);
    }
    const std::size_t stop = std::min(n, start + kResync);
    for (std::size_t i = start; i < stop; ++i) {
      double sum = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        sum += im[k];
        const double a = re[k] * rr[k] - im[k] * ri[k];
        im[k] = re[k] * ri[k] + im[k] * rr[k];
        re[k] = a;
      }
      out[i] = sum;
    }
  }
  return out;
}

}  // namespace raisc
