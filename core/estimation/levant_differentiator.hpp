#pragma once
// Levant's robust exact differentiator of order n (Levant 2003, the
// recursive form), the sliding-mode family's own estimator:
//   z_0' = v_0,  v_0 = -lambda_n L^(1/(n+1)) |z_0 - f|^(n/(n+1)) sign(z_0 - f) + z_1
//   z_i' = v_i,  v_i = -lambda_(n-i) L^(1/(n-i+1)) |z_i - v_(i-1)|^((n-i)/(n-i+1)) sign(z_i - v_(i-1)) + z_(i+1)
//   z_n' = -lambda_0 L sign(z_n - v_(n-1))
// with lambda_0..5 = 1.1, 1.5, 2, 3, 5, 8 and L >= |f^(n+1)|. Then z_i
// tracks f^(i); with measurement noise of magnitude eps the error of z_i is
// O(eps^((n+1-i)/(n+1))) (and O(L T^(n+1-i)) from the sampling period T).
// Integrated by explicit Euler at the sampling period.
//
// The step is written once over the value type (levant_update: double for
// LevantDifferentiator, a lane vector for the closed loop in lanes), its
// fractional powers exp(p log|x|) with the lanes' exp and log
// (core/simd/lanes.hpp, abs_pow) and the last, |x|^(1/2), a square root,
// so both paths give the same bits.
#include <array>
#include <vector>

#include "core/estimation/stroke_clock.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

constexpr int kLevantMaxOrder = 5;

/// The differentiator's constants: its order n in [1, 5], the gains
/// lambda_(n-i) L^(1/(n-i+1)) of v_i (i = 0..n) and the period T [s].
struct LevantCoeffs {
  int order = 2;
  std::array<double, kLevantMaxOrder + 1> gain{};
  double period = 0.0;
  /// Throws std::invalid_argument unless order in [1, 5], L > 0, T > 0.
  LevantCoeffs(int order, double lipschitz, double period);
  LevantCoeffs() = default;
};

/// The state z_0..z_n (z_i ~ f^(i)) and whether a sample has come.
template <class T>
struct LevantStateT {
  std::array<T, kLevantMaxOrder + 1> z{};
  bool started = false;
};

/// One sample f: z_0 = f at the first, then one Euler step of the
/// recursion above. gain: c.gain as T (each lane its own L).
template <class T>
RAISC_KERNEL void levant_update(const LevantCoeffs& c, const T* gain, LevantStateT<T>& s, const T& f) {
  using namespace simd;
  if (!s.started) {
    s.z[0] = f;
    s.started = true;
    return;
  }
  const int n = c.order;
  T v[kLevantMaxOrder + 1];
  T prev = f;  // the quantity z_i tracks: f for i = 0, v_(i-1) after
  for (int i = 0; i < n; ++i) {
    // |e|^p sign(e), p = (n - i)/(n - i + 1): the last (p = 1/2) a square
    // root (correctly rounded, and cheaper than exp and log).
    const T e = s.z[static_cast<std::size_t>(i)] - prev;
    const T mag = n - i == 1 ? sqrt(abs(e)) : abs_pow(e, static_cast<double>(n - i) / (n - i + 1));
    v[i] = -gain[i] * (sign(e) * mag) + s.z[static_cast<std::size_t>(i) + 1];
    prev = v[i];
  }
  v[n] = -gain[n] * sign(s.z[static_cast<std::size_t>(n)] - prev);
  for (int i = 0; i <= n; ++i) s.z[static_cast<std::size_t>(i)] += c.period * v[i];
}

/// The differentiator's z carried tau [s] on by its own derivatives (Taylor
/// to its order n, Horner's form): stroke = sum_i z_i tau^i / i!,
/// rate = sum_(i>=1) z_i tau^(i-1) / (i-1)!.
template <class T>
RAISC_KERNEL void levant_carry(const LevantStateT<T>& s, int n, double tau, T& stroke, T& rate) {
  T p = s.z[static_cast<std::size_t>(n)], r = p;
  for (int i = n - 1; i >= 0; --i) p = s.z[static_cast<std::size_t>(i)] + tau / (i + 1) * p;
  for (int i = n - 1; i >= 1; --i) r = s.z[static_cast<std::size_t>(i)] + tau / i * r;
  stroke = p, rate = r;
}

/// The `levant` estimator's stroke and stroke rate on value type T (double,
/// or a lane vector with each lane's gains): the differentiator fed the
/// fresh stroke readings only (StrokeClock), at the sensor's own period
/// h T, and carried to the present. After its Euler step on the reading of
/// t_k - d T its z describes one own period later; the present is tau =
/// (age - h) T after that (age: periods since the reading's instant, d at
/// a fresh one; tau = -T with neither delay nor hold).
template <class T>
class LevantStroke {
 public:
  LevantStroke() = default;
  /// c: the differentiator at period timing.hold T; period: the controller's, T [s].
  LevantStroke(const StrokeTiming& timing, const LevantCoeffs& c, double period) : clock_(timing), c_(c), T_(period) {}
  /// This sample's stroke reading y [m] in; the stroke [m] and rate [m/s] out.
  /// gain: c.gain as T.
  void update(const T* gain, const T& y, T& stroke, T& rate) {
    if (clock_.tick()) levant_update(c_, gain, s_, y);
    levant_carry(s_, c_.order, (clock_.age() - clock_.hold()) * T_, stroke, rate);
  }
  const StrokeTiming& timing() const { return clock_.timing(); }
  const LevantCoeffs& coeffs() const { return c_; }

 private:
  StrokeClock clock_;
  LevantCoeffs c_;
  double T_ = 0.0;
  LevantStateT<T> s_;
};

/// The scalar differentiator.
class LevantDifferentiator {
 public:
  /// order n in [1, 5]; L > 0; period T > 0.
  LevantDifferentiator(int order, double lipschitz, double period);
  /// Feeds one sample f(t_k); returns z (z[0] ~ f, z[1] ~ f', ...).
  const std::vector<double>& update(double f);
  const std::vector<double>& z() const { return z_; }
  const LevantCoeffs& coeffs() const { return c_; }
  const LevantStateT<double>& state() const { return s_; }

 private:
  LevantCoeffs c_;
  LevantStateT<double> s_;
  std::vector<double> z_;  // s_.z[0..n], for update()'s callers
};

}  // namespace raisc
