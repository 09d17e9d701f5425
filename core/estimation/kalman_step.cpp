// The Kalman filter's one-step recursion in whole vectors (kalman_estimator.hpp,
// QuarterCarKalman::Step). Built with the lane flags (core/CMakeLists.txt);
// the vectors stay inside this file, the interface is plain doubles.
#include <cstring>

#include "core/estimation/kalman_estimator.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

void QuarterCarKalman::step(const Step& s, double* x, double* fx, const double* y, double q) {
  using simd::Vec;
  constexpr int L = simd::kLanes, V = kPad / L;
  static_assert(kPad % L == 0, "the padded column must be whole vectors");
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
  double out[kPad];
  std::memcpy(out, a, sizeof out);
  for (int i = 0; i < s.n; ++i) x[i] = out[i];
  // F x+ for the next sample.
  for (int v = 0; v < V; ++v) a[v] = Vec{};
  for (int j = 0; j < s.n; ++j) {
    const double xj = out[j];
    for (int v = 0; v < V; ++v) a[v] += load(s.F[j] + v * L) * xj;
  }
  std::memcpy(fx, a, sizeof a);
}

}  // namespace raisc
