// The Kalman filter's one-step recursion in whole vectors (kalman_estimator.hpp,
// QuarterCarKalman::Step), two doubles each (simd::Vec2, SSE2: the scalar
// path's kernel must not switch the core to its AVX clock); the vectors stay
// inside this file, the interface is plain doubles.
#include <cstring>

#include "core/estimation/kalman_estimator.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

namespace {

using Vec = simd::Vec2;
constexpr int L = 2;
using Column = double[QuarterCarKalman::kPad];

[[gnu::always_inline]] inline Vec load(const double* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// a = M x over the first V pairs of rows: sum_j M[j] x_j, j = 0..n-1 in
/// this order, M stored by padded columns.
template <int V>
[[gnu::always_inline]] inline void columns_times(Vec (&a)[V], const Column* M, const double* x, int n) {
  for (int v = 0; v < V; ++v) a[v] = Vec{};
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    for (int v = 0; v < V; ++v) a[v] += load(M[j] + v * L) * xj;
  }
}

/// The step over the first V pairs of rows, those holding the n states
/// (V = ceil(n / 2)): the rows past n are zero in F, g and K, so leaving
/// them out changes no state's sum. Fixed trip counts (no calls, the
/// accumulators in registers).
template <int V>
void step_rows(const QuarterCarKalman::Step& s, const QuarterCarKalman::Step& next, double* x, double* fx,
               const double* y, double q) {
  // x+ = (F x) + g q + K y: the part that waits for this sample's readings.
  Vec a[V];
  for (int v = 0; v < V; ++v) a[v] = load(fx + v * L) + load(s.g + v * L) * q;
  for (int c = 0; c < s.m; ++c) {
    const double yc = y[c];
    for (int v = 0; v < V; ++v) a[v] += load(s.K[c] + v * L) * yc;
  }
  std::memcpy(x, a, sizeof a);
  // F x+ for the next sample.
  columns_times(a, next.F, x, s.n);
  std::memcpy(fx, a, sizeof a);
}

/// x <- (Ad x) + Bd q over the first V pairs of rows.
template <int V>
void predict_rows(const QuarterCarKalman::Predict& p, double* x, double q) {
  Vec a[V];
  columns_times(a, p.A, x, p.n);
  for (int v = 0; v < V; ++v) a[v] += load(p.b + v * L) * q;
  std::memcpy(x, a, sizeof a);
}

}  // namespace

void QuarterCarKalman::predict(const Predict& p, double* x, double q) {
  switch ((p.n + 1) / 2) {
    case 1: return predict_rows<1>(p, x, q);
    case 2: return predict_rows<2>(p, x, q);
    case 3: return predict_rows<3>(p, x, q);
    case 4: return predict_rows<4>(p, x, q);
    case 5: return predict_rows<5>(p, x, q);
    case 6: return predict_rows<6>(p, x, q);
    default: return predict_rows<7>(p, x, q);
  }
}

void QuarterCarKalman::step(const Step& s, const Step& next, double* x, double* fx, const double* y, double q) {
  static_assert(kPad % 2 == 0 && kPad / 2 == 7, "the dispatch below covers 1..7 pairs");
  switch ((s.n + 1) / 2) {
    case 1: return step_rows<1>(s, next, x, fx, y, q);
    case 2: return step_rows<2>(s, next, x, fx, y, q);
    case 3: return step_rows<3>(s, next, x, fx, y, q);
    case 4: return step_rows<4>(s, next, x, fx, y, q);
    case 5: return step_rows<5>(s, next, x, fx, y, q);
    case 6: return step_rows<6>(s, next, x, fx, y, q);
    default: return step_rows<7>(s, next, x, fx, y, q);
  }
}

}  // namespace raisc
