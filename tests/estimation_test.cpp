// State estimation (core/estimation): the Kalman filter's consistency and
// accuracy, Levant's differentiator against its theory, and the estimators
// in the closed loop.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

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
  QuarterCarKalman::Channels ch;
  ch.r_body_acc = ch.r_wheel_acc = 0.062 * 0.062;
  ch.r_stroke = 5e-5 * 5e-5;
  ch.bias_intensity = 0;  // the truth has no bias: the 4 physical states
  const QuarterCarKalman proto(v, T, phi, ch);
  // Truth: the filter's own discrete model, driven by the road-velocity
  // noise Qd and measurement noise R (the filter is told the truth).
  using Mat = QuarterCarKalman::Mat;
  using Vec = QuarterCarKalman::Vec;
  auto draw = [](Rng& g) {
    Vec z;
    for (int i = 0; i < z.size(); ++i) z(i) = g.normal();
    return z;
  };
  Eigen::SelfAdjointEigenSolver<Mat> qe(proto.Qd());
  const Mat Qs = qe.eigenvectors() * qe.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  const Eigen::VectorXd rs = proto.R().diagonal().cwiseSqrt();
  const int runs = 100, steps = 4000;
  Rng rng(42);
  double nees = 0;
  for (int r = 0; r < runs; ++r) {
    QuarterCarKalman kf = proto;
    // Start the truth from the filter's steady-state uncertainty around 0.
    Eigen::SelfAdjointEigenSolver<Mat> pe(kf.covariance());
    const Mat Ps = pe.eigenvectors() * pe.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
    Vec x = Ps * draw(rng);
    double f_prev = 0;
    for (int k = 1; k <= steps; ++k) {
      const double f = 300.0 * std::sin(2 * std::numbers::pi * 1.7 * k * T + r);
      x = kf.Ad() * x + kf.Bd() * f_prev + Qs * draw(rng);
      QuarterCarKalman::YVec y = kf.C() * x + kf.D() * f;
      for (int i = 0; i < y.size(); ++i) y(i) += rs(i) * rng.normal();
      kf.update(y, f);
      f_prev = f;
    }
    const Eigen::Vector4d e = (x - kf.state()).head<4>();
    nees += e.dot(kf.covariance().topLeftCorner<4, 4>().ldlt().solve(e));
  }
  const double n = 4, lo = chi2_quantile(n * runs, -1.959964) / runs, hi = chi2_quantile(n * runs, 1.959964) / runs;
  INFO("mean NEES " << nees / runs << ", 95 % band [" << lo << ", " << hi << "]");
  CHECK(nees / runs > lo);
  CHECK(nees / runs < hi);
}

TEST_CASE("with every noise near zero the Kalman estimate tracks the true state of the continuous car", "[estimation][kalman]") {
  const VehicleParams v;
  const double T = 2e-4;
  RoadConfig rc;
  rc.road_class = "B";
  const double duration = 20.0;
  const RoadSignal road = make_road(rc, duration + 1, 7);
  QuarterCarKalman::Channels ch;
  ch.r_body_acc = ch.r_wheel_acc = 1e-6;
  ch.r_stroke = 1e-12;
  QuarterCarKalman kf(v, T, road_phi("B", 40), ch);
  Eigen::Matrix4d A;
  Eigen::Vector4d B, G;
  QuarterCarKalman::continuous(v, A, B, G);
  // Truth in physical coordinates [x_b, v_b, x_w, v_w], RK4 with 10 sub-steps per sample.
  double xb = road.at(0), vb = 0, xw = road.at(0), vw = 0;
  auto deriv = [&](double t, const double s[4], double d[4]) {
    const double str = s[0] - s[2], rate = s[1] - s[3], e = s[2] - road.at(t);
    const double fs = -v.spring_stiffness * str - v.damping * rate;
    d[0] = s[1];
    d[1] = fs / v.sprung_mass;
    d[2] = s[3];
    d[3] = (-fs - v.tire_stiffness * e) / v.unsprung_mass;
  };
  double err[4] = {0, 0, 0, 0}, ref[4] = {0, 0, 0, 0};
  const int sub = 10;
  const double h = T / sub;
  for (long k = 0; k < static_cast<long>(duration / T); ++k) {
    const double t = k * T;
    double s[4] = {xb, vb, xw, vw};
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
    const double tn = t + T;
    double d[4];
    deriv(tn, s, d);
    QuarterCarKalman::YVec y(3);
    y << d[1], d[3], xb - xw;
    kf.update(y, 0.0);
    if (tn < 5.0) continue;
    const double truth[4] = {xb - xw, vb, xw - road.at(tn), vw};
    for (int i = 0; i < 4; ++i) {
      err[i] += (kf.state()(i) - truth[i]) * (kf.state()(i) - truth[i]);
      ref[i] += truth[i] * truth[i];
    }
  }
  for (int i = 0; i < 4; ++i) {
    INFO("state " << i << ": RMS error / RMS state = " << std::sqrt(err[i] / ref[i]));
    CHECK(std::sqrt(err[i] / ref[i]) < 0.01);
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
