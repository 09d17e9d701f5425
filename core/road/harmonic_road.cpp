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

}  // namespace raisc
