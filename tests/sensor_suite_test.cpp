// The sensor model (core/sensor/sensor_suite.hpp): each imperfection has a
// measured effect, and the same seed gives the same readings.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/sensor/sensor_suite.hpp"

using namespace raisc;

namespace {
constexpr double kT = 2e-4, kArea = 3.35e-4;

SensorSuite clean() {
  SensorSuite s;
  s.suite = "realistic";
  for (SensorChannel* c : {&s.body_acc, &s.wheel_acc, &s.stroke, &s.load_pressure}) *c = SensorChannel{};
  return s;
}

/// Stroke readings for a true stroke signal f(t).
template <class F>
std::vector<double> read_stroke(const SensorSuite& s, F f, long n, std::uint64_t seed = 1) {
  SensorBank bank(s, kT, kArea, seed);
  std::vector<double> y;
  for (long k = 0; k < n; ++k) {
    Measurement m;
    m.t = k * kT;
    m.stroke = f(m.t);
    y.push_back(bank.sample(m).stroke);
  }
  return y;
}
}  // namespace

TEST_CASE("bias, delay, quantisation, bandwidth and sample rate each do what they say", "[sensor]") {
  auto sine = [](double t) { return 0.01 * std::sin(2 * std::numbers::pi * 5.0 * t); };
  SensorSuite s = clean();
  const auto ref = read_stroke(s, sine, 5000);
  for (long k = 0; k < 5000; ++k) REQUIRE(ref[static_cast<std::size_t>(k)] == sine(k * kT));  // a clean sensor is exact

  s = clean();
  s.stroke.bias = 1e-3;
  const auto b = read_stroke(s, sine, 5000);
  for (std::size_t k = 0; k < b.size(); ++k) CHECK(b[k] - ref[k] == Approx(1e-3).margin(1e-15));

  s = clean();
  s.stroke.delay_s = 10 * kT;
  const auto d = read_stroke(s, sine, 5000);
  for (std::size_t k = 10; k < d.size(); ++k) CHECK(d[k] == ref[k - 10]);

  s = clean();
  s.stroke.quantisation = 1e-3;
  const auto q = read_stroke(s, sine, 5000);
  double qmax = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    CHECK(std::abs(q[k] / 1e-3 - std::round(q[k] / 1e-3)) < 1e-9);  // on the grid
    qmax = std::max(qmax, std::abs(q[k] - ref[k]));
  }
  CHECK(qmax <= 0.5e-3 + 1e-12);

  // A first-order low-pass at its corner: gain 1/sqrt(2) (within the
  // discretisation at 5 kHz).
  s = clean();
  s.stroke.bandwidth_hz = 50.0;
  auto corner = [](double t) { return std::sin(2 * std::numbers::pi * 50.0 * t); };
  const auto lp = read_stroke(s, corner, 20000);
  double peak = 0;
  for (std::size_t k = 10000; k < lp.size(); ++k) peak = std::max(peak, std::abs(lp[k]));
  CHECK(peak == Approx(1.0 / std::sqrt(2.0)).epsilon(0.02));

  // 500 Hz sampling in a 5 kHz loop: each reading held for 10 samples.
  s = clean();
  s.stroke.sample_rate_hz = 500.0;
  const auto h = read_stroke(s, sine, 100);
  for (std::size_t k = 0; k < h.size(); ++k) CHECK(h[k] == ref[k - k % 10]);

  // White noise: the standard deviation asked for.
  s = clean();
  s.stroke.noise = 2e-3;
  const auto n = read_stroke(s, sine, 20000);
  double v = 0;
  for (std::size_t k = 0; k < n.size(); ++k) v += (n[k] - sine(k * kT)) * (n[k] - sine(k * kT));
  CHECK(std::sqrt(v / n.size()) == Approx(2e-3).epsilon(0.03));
}

TEST_CASE("same seed, same readings, another seed, other noise", "[sensor]") {
  SensorSuite s;  // the realistic datasheet suite
  s.suite = "realistic";
  auto f = [](double t) { return 0.01 * std::sin(7 * t); };
  CHECK(read_stroke(s, f, 3000, 9) == read_stroke(s, f, 3000, 9));
  CHECK(read_stroke(s, f, 3000, 9) != read_stroke(s, f, 3000, 10));
}

TEST_CASE("a suite's bad values are refused with the key and the rule", "[sensor]") {
  SensorSuite s;
  s.suite = "realistic";
  CHECK(s.validate(kT).empty());
  s.stroke.noise = -1;
  CHECK_THAT(s.validate(kT), Catch::Contains("sensors.stroke.noise") && Catch::Contains(">= 0"));
  s = SensorSuite{};
  s.suite = "realistic";
  s.body_acc.bandwidth_hz = 3000;
  CHECK_THAT(s.validate(kT), Catch::Contains("sensors.body_acc.bandwidth_hz") && Catch::Contains("Nyquist"));
  s = SensorSuite{};
  s.suite = "realistic";
  s.levant.order = 1;
  CHECK_THAT(s.validate(kT), Catch::Contains("sensors.levant.order"));
}
