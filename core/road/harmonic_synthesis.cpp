// synthesize_harmonics (harmonic_road.hpp) in lanes: the samples of
// simd::kLanes re-synchronisation blocks advance together, one block per
// lane. A sample's sum over its M harmonics is a chain of M dependent
// additions (its order fixed, K = 1..M), so one block at a time waits on
// that chain; lanes run kLanes chains at once with the same operations in
// each, so every sample has the bits of the one-block-at-a-time loop.
// Built with the lane flags (core/CMakeLists.txt).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/parallel/interrupt.hpp"
#include "core/road/harmonic_road.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

std::vector<double> synthesize_harmonics(const std::vector<Harmonic>& h, double dt, std::size_t n) {
  using simd::Vec;
  constexpr int L = simd::kLanes;
  constexpr std::size_t kResync = 1024;
  const std::size_t m = h.size();
  std::vector<double> out(n, 0.0);
  std::vector<double> rr(m), ri(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double w = 2.0 * std::numbers::pi * h[k].frequency * dt;
    rr[k] = std::cos(w);
    ri[k] = std::sin(w);
  }
  std::vector<Vec> re(m), im(m);
  const std::size_t blocks = (n + kResync - 1) / kResync;
  for (std::size_t b0 = 0; b0 < blocks; b0 += L) {
    throw_if_interrupted();  // a long road is the larger part of a long run
    // Each lane's phasors at its block's first sample, exactly.
    for (std::size_t k = 0; k < m; ++k)
      for (int l = 0; l < L; ++l) {
        const std::size_t start = (b0 + l) * kResync;
        const double arg = 2.0 * std::numbers::pi * h[k].frequency * dt * static_cast<double>(start) + h[k].phase;
        re[k][l] = h[k].amplitude * std::cos(arg);
        im[k][l] = h[k].amplitude * std::sin(arg);
      }
    const std::size_t first = b0 * kResync;
    const std::size_t len = std::min(kResync, n - first);  // the longest lane's block (the first)
    for (std::size_t i = 0; i < len; ++i) {
      Vec sum = Vec{};
      for (std::size_t k = 0; k < m; ++k) {
        sum += im[k];
        const Vec a = re[k] * rr[k] - im[k] * ri[k];
        im[k] = re[k] * ri[k] + im[k] * rr[k];
        re[k] = a;
      }
      for (int l = 0; l < L; ++l) {
        const std::size_t at = first + l * kResync + i;
        if (at < n) out[at] = sum[l];
      }
    }
  }
  return out;
}

}  // namespace raisc
