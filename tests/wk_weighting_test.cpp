// ISO 2631-1 Wk against the standard's table, analog and as the digital
// filter the simulator runs.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "core/signal/wk_weighting.hpp"

using namespace raisc;

namespace {
/// The RMS gain of a digital weighting filter on a sine of f Hz at fs (the
/// second half of 40 s, past the transient).
template <class Filter>
double digital_gain(double f, double fs) {
  Filter w(fs);
  double s2 = 0, y2 = 0;
  const long n = static_cast<long>(fs * 40.0);
  for (long k = 0; k < n; ++k) {
    const double x = std::sin(2 * M_PI * f * k / fs);
    const double y = w.step(x);
    if (k > n / 2) s2 += x * x, y2 += y * y;
  }
  return std::sqrt(y2 / s2);
}
}  // namespace

TEST_CASE("Wk analog gains match the ISO 2631-1 table", "[wk]") {
  // (f Hz, weighting factor) from ISO 2631-1 Table 3 (Wk).
  const std::pair<double, double> table[] = {{0.5, 0.418}, {1.0, 0.482}, {2.0, 0.531}, {4.0, 0.967},
                                             {6.3, 1.054}, {10.0, 0.988}, {16.0, 0.768}, {31.5, 0.405},
                                             {63.0, 0.186}};
  for (auto [f, w] : table) {
    INFO("f = " << f << " Hz");
    CHECK(wk_gain(f) == Approx(w).epsilon(0.03));
  }
}

TEST_CASE("digital Wk filter reproduces the analog gain on sines", "[wk]") {
  const double fs = 10000.0;
  for (double f : {1.0, 6.3, 31.5}) {
    INFO("f = " << f);
    CHECK(digital_gain<WkFilter>(f, fs) == Approx(wk_gain(f)).epsilon(0.01));
  }
}

TEST_CASE("We is ISO 2631-1's rotational weighting: its definition's gains, and as a digital filter", "[wk]") {
  // The definition (band limit 0.4-100 Hz at Q = 1/sqrt 2; a-v transition
  // f3 = f4 = 1 Hz, Q4 = 0.63; no upward step), written out independently.
  auto analog = [](double f) {
    const std::complex<double> s(0.0, 2.0 * M_PI * f);
    const double w1 = 2 * M_PI * 0.4, w2 = 2 * M_PI * 100.0, w4 = 2 * M_PI * 1.0, q = 1.0 / std::sqrt(2.0);
    const auto hp = s * s / (s * s + s * w1 / q + w1 * w1);
    const auto lp = w2 * w2 / (s * s + s * w2 / q + w2 * w2);
    const auto tr = (1.0 + s / w4) / (1.0 + s / (0.63 * w4) + s * s / (w4 * w4));
    return std::abs(hp * lp * tr);
  };
  for (double f : {0.5, 1.0, 2.0, 6.3, 20.0}) {
    INFO("f = " << f << " Hz");
    CHECK(we_gain(f) == Approx(analog(f)).epsilon(1e-12));
  }
  CHECK(we_gain(10.0) == Approx(0.1).epsilon(0.02));  // 1/f above the transition
  const double fs = 10000.0;
  for (double f : {1.0, 6.3}) {
    INFO("f = " << f);
    CHECK(digital_gain<WeFilter>(f, fs) == Approx(we_gain(f)).epsilon(0.01));
  }
  CHECK(vibration_total_value(0.3, 0.5, 0.0) == Approx(std::sqrt(0.09 + 0.04)));
}
