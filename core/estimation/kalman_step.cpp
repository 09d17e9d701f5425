// The Kalman filter's one-step recursion in whole vectors (kalman_estimator.hpp,
// QuarterCarKalman::Step), two doubles each (simd::Vec2, SSE2: the scalar
// path's kernel must not switch the core to its AVX clock); the vectors stay
// inside this file, the interface is plain doubles.
#include <cstring>

#include "core/estimation/kalman_estimator.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

void QuarterCarKalman::step(const Step& s, double* x, double* fx, const double* y, double q) {
  using Vec = simd::Vec2;
  constexpr int L = 2;
  static_assert(kPad % L == 0, "the padded column must be whole vectors");
  constexpr int V = kPad / L;  // whole padded columns (the rows past n are 0): fixed trip counts, no calls
  auto load = [](const double* p) {
    Vec v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  // x+ = (F x) + g q + K y: the part that waits for this sample's readings.
  Vec a[V];
  for (int v = 0; v < V; ++v) a[v] = load(fx + v * L) + load(s.g + v * L) * q;
  for (int c = 0; c < s.m; ++c) {
    const double yc = y[c];
    for (int v = 0; v < V; ++v) a[v] += load(s.K[c] + v * L) * yc;
  }
  std::memcpy(x, a, sizeof a);
  // F x+ for the next sample.
  for (int v = 0; v < V; ++v) a[v] = Vec{};
  for (int j = 0; j < s.n; ++j) {
    const double xj = x[j];
    for (int v = 0; v < V; ++v) a[v] += load(s.F[j] + v * L) * xj;
  }
  std::memcpy(fx, a, sizeof a);
}

}  // namespace raisc
