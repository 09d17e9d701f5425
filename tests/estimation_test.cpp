// State estimation (core/estimation): the Kalman filter's consistency and
// accuracy, Levant's differentiator against its theory, and the estimators
// in the closed loop.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/estimation/estimator.hpp"
#include "core/estimation/kalman_estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/random/rng.hpp"
#include "core/road/iso8608.hpp"
#include "core/road/road_config.hpp"
#include "core/road/road_signal.hpp"

using namespace raisc;

namespace {

/// Wilson-Hilferty approximation of the chi-square quantile (k dof).
double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

double road_phi(const std::string& cls, double speed_kmh) {
  return 2.0 * std::numbers::pi * std::numbers::pi * iso8608_gq0(cls[0]) * 0.01 * speed_kmh / 3.6;
}

}  // namespace

TEST_CASE("Kalman filter on the linear passive car is consistent (NEES in its chi-square band)", "[estimation][kalman]") {
  const VehicleParams v;
  const double T = 2e-4, phi = road_phi("B", 40);
  // Every state kind: the physical states with the force, offset states of
  // the accelerometers and the force, low-pass states of every channel.
  QuarterCarKalman::Channels ch;
  const double var[4] = {0.062 * 0.062, 0.062 * 0.062, 5e-5 * 5e-5, 3.35 * 3.35};
  const double alpha[4] = {0.715, 0.715, 0.47, 0.715};
  const double bias_q[4] = {1e-3, 1e-3, 0.0, 1.0};
  for (int c = 0; c < 4; ++c) ch.sensor[c] = {true, var[c], alpha[c], bias_q[c]};
  const QuarterCarKalman proto(v, T, phi, ch);
  REQUIRE(proto.states() == 5 + 3 + 4);
  // Truth: the filter's own discrete model, driven by its process noise Qd
  // and measurement noise R (the filter is told the truth).
  using Mat = QuarterCarKalman::Mat;
  using Vec = QuarterCarKalman::Vec;
  const int n = proto.states();
  auto draw = [n](Rng& g) {
    Vec z(n);
    for (int i = 0; i < n; ++i) z(i) = g.normal();
    return z;
  };
  Eigen::SelfAdjointEigenSolver<Mat> qe(proto.Qd());
  const Mat Qs = qe.eigenvectors() * qe.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  const Eigen::VectorXd rs = proto.R().diagonal().cwiseSqrt();
  // 1000 runs: the mean NEES of 12 states has a 95 % band of +-0.30.
  const int runs = 1000, steps = 2000;
  Rng rng(42);
  double nees = 0;
  for (int r = 0; r < runs; ++r) {
    QuarterCarKalman kf = proto;
    // Start the truth from the filter's steady-state uncertainty around 0.
    Eigen::SelfAdjointEigenSolver<Mat> pe(kf.covariance());
    const Mat Ps = pe.eigenvectors() * pe.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
    Vec x = Ps * draw(rng);
    for (int k = 1; k <= steps; ++k) {
      x = kf.Ad() * x + Qs * draw(rng);
      QuarterCarKalman::YVec y = kf.C() * x;
      for (int i = 0; i < y.size(); ++i) y(i) += rs(i) * rng.normal();
      kf.update(y);
    }
    const Eigen::VectorXd e = x - kf.state();
    nees += e.dot(kf.covariance().ldlt().solve(e));
  }
  const double lo = chi2_quantile(n * runs, -1.959964) / runs, hi = chi2_quantile(n * runs, 1.959964) / runs;
  INFO("mean NEES " << nees / runs << " over " << n << " states, 95 % band [" << lo << ", " << hi << "]");
  CHECK(nees / runs > lo);
  CHECK(nees / runs < hi);
}

namespace {

/// The passive car of eq (1-2) without the cubic spring, continuous (RK4, 10
/// sub-steps per controller period) over a class B road: the truth the
/// tracking tests read through sensors.
struct ContinuousCar {
  VehicleParams v;
  RoadSignal road;
  double T, xb, vb = 0, xw, vw = 0;
  ContinuousCar(double T_, double duration) : road(make_road(b_road(), duration + 1, 7)), T(T_) {
    xb = xw = road.at(0);
  }
  static RoadConfig b_road() {
    RoadConfig rc;
    rc.road_class = "B";
    return rc;
  }
  void deriv(double t, const double s[4], double d[4]) const {
    const double str = s[0] - s[2], rate = s[1] - s[3], e = s[2] - road.at(t);
    const double fs = -v.spring_stiffness * str - v.damping * rate;
    d[0] = s[1];
    d[1] = fs / v.sprung_mass;
    d[2] = s[3];
    d[3] = (-fs - v.tire_stiffness * e) / v.unsprung_mass;
  }
  /// Advance one period from t; the true [body acc, wheel acc, stroke, force] after it.
  std::array<double, 4> step(double t) {
    double s[4] = {xb, vb, xw, vw};
    const int sub = 10;
    const double h = T / sub;
    for (int j = 0; j < sub; ++j) {
      const double tt = t + j * h;
      double k1[4], k2[4], k3[4], k4[4], q[4];
      deriv(tt, s, k1);
      for (int i = 0; i < 4; ++i) q[i] = s[i] + 0.5 * h * k1[i];
      deriv(tt + 0.5 * h, q, k2);
      for (int i = 0; i < 4; ++i) q[i] = s[i] + 0.5 * h * k2[i];
      deriv(tt + 0.5 * h, q, k3);
      for (int i = 0; i < 4; ++i) q[i] = s[i] + h * k3[i];
      deriv(tt + h, q, k4);
      for (int i = 0; i < 4; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    xb = s[0], vb = s[1], xw = s[2], vw = s[3];
    double d[4];
    deriv(t + T, s, d);
    return {d[1], d[3], xb - xw, 0.0};
  }
};

/// RMS error over RMS value of the estimates of stroke, body velocity, tyre
/// deflection, wheel velocity, the spring force k_s d - F and the stroke
/// rate after 5 s of a 20 s run, reading the car through sensors with these
/// low-pass steps, offsets, transport delays and own sample periods in
/// controller samples (the sensor bank's recursions: the delay before the
/// low-pass, the first value standing for the ones before it, a new reading
/// at samples 0, h, 2h, ... held in between; no noise).
std::array<double, 6> tracking_error(QuarterCarKalman kf, const double alpha[4], const double offset[4],
                                     const int delay[4] = nullptr, const int hold[4] = nullptr) {
  const double T = 2e-4, duration = 20.0;
  ContinuousCar car(T, duration);
  double lp[4] = {0, 0, 0, 0}, held[4] = {0, 0, 0, 0};
  std::array<std::vector<double>, 4> past;  // the true values, oldest first
  std::array<double, 6> err{}, ref{};
  for (long k = 0; k < static_cast<long>(duration / T); ++k) {
    const double t = k * T, tn = t + T;
    const auto x = car.step(t);
    QuarterCarKalman::YVec y(4);
    for (int c = 0; c < 4; ++c) {
      past[c].push_back(x[c]);
      const long d = delay ? delay[c] : 0;
      const double xd = past[c][static_cast<std::size_t>(std::max(0L, k - d))];
      lp[c] = k == 0 ? xd : lp[c] + alpha[c] * (xd - lp[c]);
      if (!hold || k % hold[c] == 0) held[c] = lp[c] + offset[c];  // a new reading at the sensor's own samples
      y(c) = held[c];
    }
    kf.update(y);
    if (tn < 5.0) continue;
    const auto& e = kf.state();
    const double ks = car.v.spring_stiffness;
    const double truth[6] = {car.xb - car.xw, car.vb, car.xw - car.road.at(tn), car.vw, ks * (car.xb - car.xw),
                             car.vb - car.vw};
    const double est[6] = {e(0), e(1), e(2), e(3), ks * e(0) - e(QuarterCarKalman::kF), e(1) - e(3)};
    for (int i = 0; i < 6; ++i) {
      err[i] += (est[i] - truth[i]) * (est[i] - truth[i]);
      ref[i] += truth[i] * truth[i];
    }
  }
  for (int i = 0; i < 6; ++i) err[i] = std::sqrt(err[i] / ref[i]);
  return err;
}

}  // namespace

TEST_CASE("with every noise near zero the Kalman estimate tracks the true state of the continuous car", "[estimation][kalman]") {
  const VehicleParams v;
  const double T = 2e-4;
  QuarterCarKalman::Channels ch;
  const double var[4] = {1e-6, 1e-6, 1e-12, 1e-6};
  for (int c = 0; c < 4; ++c) ch.sensor[c].variance = var[c];
  const double none[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 0};
  const auto err = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), ch), none, zero);
  for (int i = 0; i < 6; ++i) {
    INFO("estimate " << i << ": RMS error / RMS value = " << err[i]);
    CHECK(err[i] < 0.01);
  }
}

TEST_CASE("the Kalman filter's sensor states undo the sensors' low-pass and offsets", "[estimation][kalman]") {
  // The realistic suite's filters (1 kHz accelerometers and force, 500 Hz
  // stroke at 5 kHz) and offsets (0.05 m/s^2, 1e-4 m, 6.7 N), noise near
  // zero, measured against a filter that is not told about them.
  const VehicleParams v;
  const double T = 2e-4, pi = std::numbers::pi;
  const double bw[4] = {1000, 1000, 500, 1000}, offset[4] = {0.05, -0.05, 1e-4, 6.7};
  double alpha[4];
  for (int c = 0; c < 4; ++c) alpha[c] = 1.0 - std::exp(-2.0 * pi * bw[c] * T);
  const double var[4] = {1e-6, 1e-6, 1e-12, 1e-6};
  QuarterCarKalman::Channels told, blind;
  for (int c = 0; c < 4; ++c) {
    const KalmanSettings k;  // the configuration's offset intensities; no stroke offset state
    const double q[4] = {k.bias_intensity, k.bias_intensity, 0.0, k.force_bias_intensity};
    told.sensor[c] = {true, var[c], alpha[c], q[c]};
    blind.sensor[c] = {true, var[c], 1.0, 0.0};
  }
  const auto good = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), told), alpha, offset);
  const auto bad = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), blind), alpha, offset);
  const char* names[6] = {"stroke", "body velocity", "tyre deflection", "wheel velocity", "spring force", "stroke rate"};
  std::string table;
  for (int i = 0; i < 6; ++i) table += std::string(names[i]) + ": " + std::to_string(good[i]) + " told, " + std::to_string(bad[i]) + " not told\n";
  INFO(table);
  // What the designs read: the stroke rate (HOSM-NSTSM, RAISC) to 1 %; the
  // absolute velocities (skyhook, LQR) are observable only through the
  // road model and the slow offset states: far better than blind, not 1 %.
  CHECK(good[5] < 0.01);
  CHECK(bad[5] > 5 * good[5]);
  CHECK(bad[1] > 5 * good[1]);
  CHECK(bad[3] > 5 * good[3]);
  // The spring force k_s d - F that sigma0'' reads: within 5 %, better than blind.
  CHECK(good[4] < 0.05);
  CHECK(good[4] < bad[4]);
  // The stroke estimate carries the unmodelled 1e-4 m stroke offset (k_s
  // 1e-4 m reads as a force offset, which keeps k_s d - F unbiased).
  INFO("stroke: " << good[0]);
  CHECK(good[0] < 0.1);
}

TEST_CASE("the Kalman filter told about a transport delay estimates the present state, not the delayed one", "[estimation][kalman]") {
  // 1 ms on the accelerometers and the force, 0.6 ms on the stroke (5 and
  // 3 periods at 5 kHz), the realistic low-pass filters, noise near zero:
  // a filter told about the delays (it runs 5 periods behind and carries its
  // estimate forward by the model) against one that is not told and against
  // no delay at all.
  const VehicleParams v;
  const double T = 2e-4, pi = std::numbers::pi;
  const double bw[4] = {1000, 1000, 500, 1000}, zero[4] = {0, 0, 0, 0};
  const int delay[4] = {5, 5, 3, 5};
  double alpha[4];
  for (int c = 0; c < 4; ++c) alpha[c] = 1.0 - std::exp(-2.0 * pi * bw[c] * T);
  const double var[4] = {1e-6, 1e-6, 1e-12, 1e-6};
  QuarterCarKalman::Channels told, blind;
  for (int c = 0; c < 4; ++c) {
    told.sensor[c] = {true, var[c], alpha[c], 0.0, delay[c]};
    blind.sensor[c] = {true, var[c], alpha[c], 0.0, 0};
  }
  const QuarterCarKalman told_kf(v, T, road_phi("B", 40), told);
  CHECK(told_kf.delay() == 5);
  const auto good = tracking_error(told_kf, alpha, zero, delay);
  const auto bad = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), blind), alpha, zero, delay);
  const auto none = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), blind), alpha, zero);
  const char* names[6] = {"stroke", "body velocity", "tyre deflection", "wheel velocity", "spring force", "stroke rate"};
  std::string table;
  for (int i = 0; i < 6; ++i)
    table += std::string(names[i]) + ": " + std::to_string(good[i]) + " told, " + std::to_string(bad[i]) +
             " not told, " + std::to_string(none[i]) + " no delay\n";
  INFO(table);
  // Not told, the estimates lag by 1 ms (the stroke rate's error is 7 %);
  // told, they are the present ones, the stroke and its rate within the 1 %
  // bar of the undelayed test above: what is missing is only the road's
  // unknown part over the last 1 ms (measured: 0.2 % on the stroke rate).
  for (int i : {0, 1, 3, 4, 5}) {
    INFO(names[i]);
    CHECK(good[i] < bad[i] / 3);
  }
  CHECK(good[5] < 0.01);
  CHECK(good[0] < 0.01);
  // The tyre deflection follows the road velocity, white in the model: a
  // 1 ms prediction cannot know it, so told is better but not by 3x.
  CHECK(good[2] < bad[2]);
}

TEST_CASE("the Kalman filter told about the sensors' own rates corrects with fresh readings only", "[estimation][kalman]") {
  // Accelerometers and force at 1 kHz, the stroke at 2.5 kHz (new readings
  // every 5 and 2 controller periods at 5 kHz, held in between), the
  // realistic low-pass filters, noise near zero, and a 0.6 ms delay on the
  // stroke: the periodic filter (10 phases) against one that takes every
  // held value as a new reading.
  const VehicleParams v;
  const double T = 2e-4, pi = std::numbers::pi;
  const double bw[4] = {1000, 1000, 500, 1000}, zero[4] = {0, 0, 0, 0};
  const int hold[4] = {5, 5, 2, 5}, delay[4] = {0, 0, 3, 0};
  double alpha[4];
  for (int c = 0; c < 4; ++c) alpha[c] = 1.0 - std::exp(-2.0 * pi * bw[c] * T);
  const double var[4] = {1e-6, 1e-6, 1e-12, 1e-6};
  QuarterCarKalman::Channels told, blind;
  for (int c = 0; c < 4; ++c) {
    told.sensor[c] = {true, var[c], alpha[c], 0.0, delay[c], hold[c]};
    blind.sensor[c] = {true, var[c], alpha[c], 0.0, delay[c], 1};
  }
  const QuarterCarKalman told_kf(v, T, road_phi("B", 40), told);
  CHECK(told_kf.phases() == 10);
  const auto good = tracking_error(told_kf, alpha, zero, delay, hold);
  const auto bad = tracking_error(QuarterCarKalman(v, T, road_phi("B", 40), blind), alpha, zero, delay, hold);
  const char* names[6] = {"stroke", "body velocity", "tyre deflection", "wheel velocity", "spring force", "stroke rate"};
  std::string table;
  for (int i = 0; i < 6; ++i)
    table += std::string(names[i]) + ": " + std::to_string(good[i]) + " told, " + std::to_string(bad[i]) + " not told\n";
  INFO(table);
  // Held values taken as news make the estimates stair-step with the
  // readings; the periodic filter predicts between fresh readings.
  for (int i : {0, 3, 4, 5}) {
    INFO(names[i]);
    CHECK(good[i] < bad[i] / 3);
  }
  CHECK(good[5] < 0.01);
  CHECK(good[1] < bad[1]);
  CHECK(good[2] < bad[2]);
  // Rates whose periods share no small common multiple are refused.
  QuarterCarKalman::Channels odd = told;
  odd.sensor[0].hold = 31;
  odd.sensor[1].hold = 37;
  CHECK_THROWS_WITH(QuarterCarKalman(v, T, road_phi("B", 40), odd), Catch::Contains("more than 1000"));
}

TEST_CASE("the Kalman filter with a delay and own rates drives its model with each period's own valve input", "[estimation][kalman]") {
  // The truth is the filter's own linear model (x_k = Ad x_(k-1) + Bd q_(k-1),
  // readings C x, no road), driven by a valve input q that changes every
  // period, read through delays of 5, 5, 3 and 5 periods and, in a second
  // filter, a stroke at its own rate too. Each period's input must reach the
  // filter's step and its forward predictions in its own period: then the
  // estimate is the present state to rounding (both start at zero, so the
  // observer's error never leaves zero), whatever the delays; one period off
  // and it is not.
  const VehicleParams v;
  const ActuatorParams a;
  const double T = 2e-4;
  const int delay[4] = {5, 5, 3, 5};
  for (const int stroke_hold : {1, 2}) {
    QuarterCarKalman::Channels ch;
    const double var[4] = {1e-6, 1e-6, 1e-12, 1e-6};
    for (int c = 0; c < 4; ++c) ch.sensor[c] = {true, var[c], 1.0, 0.0, delay[c], c == 2 ? stroke_hold : 1};
    QuarterCarKalman kf(v, T, road_phi("B", 40), ch, &a);
    REQUIRE(kf.delay() == 5);
    REQUIRE(kf.phases() == stroke_hold);
    const int n = kf.states();
    Rng rng(11);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<Eigen::VectorXd> past;  // x_0 .. x_k
    std::array<double, 4> held{};
    double q = 0.0, err2 = 0.0, ref2 = 0.0;
    for (int k = 0; k < 4000; ++k) {
      if (k > 0) x = kf.Ad() * x + kf.Bd() * q;  // the period that ended at k, under last period's input
      past.push_back(x);
      QuarterCarKalman::YVec y(4);
      for (int c = 0; c < 4; ++c) {
        const Eigen::VectorXd& xd = past[static_cast<std::size_t>(std::max(0, k - delay[c]))];
        if (c != 2 || k % stroke_hold == 0) held[static_cast<std::size_t>(c)] = kf.C().row(c).dot(xd);
        y(c) = held[static_cast<std::size_t>(c)];
      }
      kf.update(y, q);
      q = 2e5 * (2.0 * rng.uniform() - 1.0);  // this period's input, applied after the sample
      if (k < 100) continue;
      for (int i = 0; i < QuarterCarKalman::kPhysical; ++i) {
        err2 += (kf.state(i) - x(i)) * (kf.state(i) - x(i)) / (x.squaredNorm() + 1e-300);
        ref2 += 1.0;
      }
    }
    const double rel = std::sqrt(err2 / ref2);
    INFO("stroke hold " << stroke_hold << ": RMS error of the physical states over the state's norm " << rel);
    CHECK(rel < 1e-9);
  }
}

TEST_CASE("Levant's differentiator: the derivative error on a noisy sine scales as noise^(2/3) (n = 2)", "[estimation][levant]") {
  // Theory (Levant 2003): |z_1 - f'| <= mu eps^((n+1-1)/(n+1)) = mu eps^(2/3) for n = 2.
  const double T = 1e-5, w = 2 * std::numbers::pi * 2.0, a = 0.01;
  const double L = 1.2 * a * w * w * w;  // >= |f'''|
  std::vector<double> lx, ly;
  for (double eps : {1e-6, 3e-6, 1e-5, 3e-5, 1e-4}) {
    LevantDifferentiator d(2, L, T);
    Rng rng(5);
    double e2 = 0;
    long n = 0;
    for (long k = 0; k < static_cast<long>(3.0 / T); ++k) {
      const double t = k * T;
      const auto& z = d.update(a * std::sin(w * t) + eps * (2 * rng.uniform() - 1));
      if (t > 1.0) {
        e2 += (z[1] - a * w * std::cos(w * t)) * (z[1] - a * w * std::cos(w * t));
        ++n;
      }
    }
    lx.push_back(std::log(eps));
    ly.push_back(std::log(std::sqrt(e2 / n)));
  }
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i] / lx.size(), my += ly[i] / ly.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
  const double slope = sxy / sxx;
  INFO("log-log slope " << slope << " (theory 2/3)");
  CHECK(std::abs(slope - 2.0 / 3.0) < 0.2 * 2.0 / 3.0);
}

namespace {

/// The stroke readings of a bank whose stroke sensor reads every `hold`
/// periods, each the stroke `delay` periods earlier, of f(t) = a sin(w t),
/// fed to `e`; the RMS errors of its stroke and stroke rate against the
/// present f and f' after the first second.
struct TimedErrors {
  double stroke = 0, rate = 0, max_rate = 0;
};
constexpr double kStrokeAmp = 0.01, kStrokeW = 2 * std::numbers::pi * 5.0;  // [m], [rad/s]

TimedErrors timed_stroke_errors(Estimator& e, int delay, int hold, double T) {
  const double a = kStrokeAmp, w = kStrokeW;
  TimedErrors out;
  long n = 0;
  for (long k = 0; k < static_cast<long>(3.0 / T); ++k) {
    SensorReadings y;
    y.t = k * T;
    y.has_stroke = true;
    y.stroke = a * std::sin(w * std::max(0L, k - k % hold - delay) * T);
    const Measurement m = e.update(y);
    if (y.t > 1.0) {
      const double ds = m.stroke - a * std::sin(w * y.t), dr = m.stroke_rate - a * w * std::cos(w * y.t);
      out.stroke += ds * ds;
      out.rate += dr * dr;
      out.max_rate = std::max(out.max_rate, std::abs(m.stroke_rate));
      ++n;
    }
  }
  out.stroke = std::sqrt(out.stroke / n);
  out.rate = std::sqrt(out.rate / n);
  return out;
}

SensorSuite stroke_suite(const std::string& estimator, double delay_s, double rate_hz) {
  SensorSuite s;
  s.suite = "realistic";
  s.estimator = estimator;
  s.stroke.delay_s = delay_s;
  s.stroke.sample_rate_hz = rate_hz;
  s.levant.lipschitz = 1.2 * kStrokeAmp * kStrokeW * kStrokeW * kStrokeW;  // >= |f^(3)|, as Levant's theory asks
  return s;
}

}  // namespace

TEST_CASE("direct and Levant are told of the stroke's delay and own rate", "[estimation][levant]") {
  const double T = 2e-4;
  const VehicleParams v;
  const ActuatorParams a;
  const RoadConfig road;
  auto errors = [&](const std::string& est, double delay_s, double rate_hz, int delay, int hold) {
    const auto e = make_estimator(stroke_suite(est, delay_s, rate_hz), v, a, road, T);
    return timed_stroke_errors(*e, delay, hold, T);
  };
  SECTION("no delay, the controller's rate: the estimate describes the present sample") {
    // The differentiator's z after the step on f(t_k) describes t_k + T
    // (explicit Euler); the estimator carries it back to t_k.
    const SensorSuite s = stroke_suite("levant", 0, 0);
    LevantDifferentiator d(s.levant.order, s.levant.lipschitz, T);
    const auto e = make_estimator(s, v, a, road, T);
    double raw = 0, est = 0;
    for (long k = 0; k < static_cast<long>(3.0 / T); ++k) {
      SensorReadings y;
      y.has_stroke = true;
      y.stroke = kStrokeAmp * std::sin(kStrokeW * k * T);
      const Measurement m = e->update(y);
      const auto& z = d.update(y.stroke);
      if (k * T > 1.0) {
        raw += (z[0] - y.stroke) * (z[0] - y.stroke);
        est += (m.stroke - y.stroke) * (m.stroke - y.stroke);
      }
    }
    INFO("RMS stroke error " << std::sqrt(est) << " against the raw z_0's " << std::sqrt(raw) << " (sums)");
    CHECK(est < 0.1 * raw);
  }
  SECTION("a delay of 5 periods (1 ms): Levant carries its estimate over it") {
    const TimedErrors told = errors("levant", 5 * T, 0, 5, 1), untold = errors("levant", 0, 0, 5, 1);
    const TimedErrors none = errors("levant", 0, 0, 0, 1);  // the differentiator's own error
    INFO("stroke " << told.stroke << " against " << untold.stroke << " m (" << none.stroke << " without the delay), rate "
                   << told.rate << " against " << untold.rate << " m/s (" << none.rate << ")");
    // Told, the delay adds nothing measurable to the differentiator's own
    // error; not told, it dominates.
    CHECK(told.stroke < 0.01 * untold.stroke);
    CHECK(told.rate < 1.05 * none.rate);
    CHECK(untold.rate > 5 * none.rate);
  }
  SECTION("a stroke sensor at 1 kHz (held 5 periods): fresh readings only") {
    const TimedErrors lt = errors("levant", 0, 1000, 0, 5), lu = errors("levant", 0, 0, 0, 5);
    const TimedErrors dt = errors("direct", 0, 1000, 0, 5), du = errors("direct", 0, 0, 0, 5);
    const double peak = kStrokeAmp * kStrokeW;  // |f'| at most
    INFO("Levant stroke " << lt.stroke << " against " << lu.stroke << " m, rate " << lt.rate << " against " << lu.rate << " m/s; direct rate " << dt.rate << " against "
                        << du.rate << " m/s, its largest " << dt.max_rate << " against " << du.max_rate);
    CHECK(lt.rate < 0.25 * lu.rate);
    CHECK(lt.stroke < 0.25 * lu.stroke);
    // Direct: the difference of fresh readings over their period, not a
    // zero then the whole change in one period.
    CHECK(dt.max_rate < 1.01 * peak);
    CHECK(du.max_rate > 4 * peak);
    CHECK(dt.rate < 0.25 * du.rate);
    // Both: 1 kHz and a delay of 3 periods.
    const TimedErrors bt = errors("levant", 3 * T, 1000, 3, 5), bu = errors("levant", 0, 0, 3, 5);
    INFO("delayed and held: Levant stroke " << bt.stroke << " against " << bu.stroke << " m, rate " << bt.rate
                                            << " against " << bu.rate << " m/s");
    CHECK(bt.stroke < 0.25 * bu.stroke);
    CHECK(bt.rate < 0.25 * bu.rate);
  }
}
