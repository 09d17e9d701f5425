#include "core/control/preview_lqr.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/config/config_error.hpp"

namespace raisc {

namespace {
using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Mat8 = Eigen::Matrix<double, 8, 8>;
using Vec8 = Eigen::Matrix<double, 8, 1>;

void check_horizon(double horizon) {
  if (!(std::isfinite(horizon) && horizon >= 0.0))
    throw ConfigError("preview horizon = " + std::to_string(horizon) + ": must be a finite number of seconds >= 0");
}
}  // namespace

std::vector<double> preview_weights(const LqrSolution& s, const LinearQuarterCar& car, double dt, int points) {
  const int n = points - 1;
  std::vector<double> c(static_cast<std::size_t>(std::max(points, 0)), 0.0);
  if (n <= 0) return c;
  const Mat4 AcT = s.Ac.transpose();
  const Mat4 step = (AcT * dt).exp();
  // b' = R^-1 B' Ac'^-1, y_i = exp(Ac' i dt) P G.
  const Eigen::RowVector4d b = (car.B.transpose() / s.R) * AcT.inverse();
  Vec4 y = s.P * car.G;
  std::vector<double> m(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec4 y1 = step * y;
    m[static_cast<std::size_t>(i)] = b.dot(y1 - y) / dt;
    y = y1;
  }
  for (int j = 0; j <= n; ++j) {
    const double before = j > 0 ? m[static_cast<std::size_t>(j - 1)] : 0.0;
    const double after = j < n ? m[static_cast<std::size_t>(j)] : 0.0;
    c[static_cast<std::size_t>(j)] = before - after;
  }
  return c;
}

H2Response h2_preview_response(const VehicleParams& v, const LqrParams& p, double horizon, double phi) {
  check_horizon(horizon);
  const LinearQuarterCar car = linear_quarter_car(v);
  const LqrSolution s = lqr_solution(v, p);
  const Mat4& Ac = s.Ac;
  if ((Ac.eigenvalues().real().array() >= 0.0).any())
    throw ConfigError("h2_preview_response: the closed loop A - B K is not stable");
  const Eigen::RowVector4d Bt_R = car.B.transpose() / s.R;  // R^-1 B'
  // [z; q]' = H [z; q] on [-T, 0): q(t) = exp(-Ac' t) P G, the
  // feedforward R^-1 B' q, z(-T) = 0. q is taken from P G by powers of
  // exp(Ac' h) (decaying: exact), z by steps of exp(H h) from each exact q;
  // the Gramian int_{-T}^0 x x' dt by composite Simpson on the steps (one
  // exponential of H over the whole horizon would lose the fast modes).
  Mat8 H = Mat8::Zero();
  H.topLeftCorner<4, 4>() = Ac;
  H.topRightCorner<4, 4>() = -car.B * Bt_R;
  H.bottomRightCorner<4, 4>() = -Ac.transpose();
  Mat8 W8 = Mat8::Zero();
  Vec4 z = Vec4::Zero();
  if (horizon > 0.0) {
    const double rho = std::max(1.0, Ac.eigenvalues().cwiseAbs().maxCoeff());
    int m = std::max(2000, static_cast<int>(std::ceil(horizon * rho / 0.02)));
    m += m % 2;
    const double h = horizon / m;
    std::vector<Vec4> q(static_cast<std::size_t>(m + 1));
    const Mat4 back = (Ac.transpose() * h).exp();
    q[static_cast<std::size_t>(m)] = s.P * car.G;  // t = 0
    for (int k = m; k > 0; --k) q[static_cast<std::size_t>(k - 1)] = back * q[static_cast<std::size_t>(k)];
    const Mat8 step = (H * h).exp();
    for (int k = 0; k <= m; ++k) {
      Vec8 x;
      x << z, q[static_cast<std::size_t>(k)];
      W8 += (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0)) * (x * x.transpose());
      if (k < m) z = (step * x).head<4>();
    }
    W8 *= h / 3.0;
  }
  const Vec4 z0 = z + car.G;  // z(0-) + G: the impulse itself
  const Mat4 Y = lyapunov(Ac, z0 * z0.transpose());
  const Eigen::RowVector4d K = s.K.transpose();
  auto variance = [&](const Eigen::RowVector4d& cz, const Eigen::RowVector4d& cq) {
    Eigen::Matrix<double, 1, 8> c8;
    c8 << cz, cq;
    return std::max(0.0, phi * ((c8 * W8 * c8.transpose())(0, 0) + (cz * Y * cz.transpose())(0, 0)));
  };
  const Eigen::RowVector4d zero = Eigen::RowVector4d::Zero();
  const Eigen::RowVector4d e0(1, 0, 0, 0), e2(0, 0, 1, 0);
  H2Response r;
  r.rms_body_acc = std::sqrt(variance(car.Ca.transpose() - car.Da * K, -car.Da * Bt_R));
  r.rms_stroke = std::sqrt(variance(e0, zero));
  r.rms_tire_load_ratio = car.tire_load_per_deflection * std::sqrt(variance(e2, zero));
  r.rms_force = std::sqrt(variance(-K, -Bt_R));
  return r;
}

H2Response harmonic_preview_response(const VehicleParams& v, const LqrParams& p, double horizon,
                                     const std::vector<Harmonic>& road) {
  check_horizon(horizon);
  using C4 = Eigen::Matrix4cd;
  using V4 = Eigen::Vector4cd;
  const LinearQuarterCar car = linear_quarter_car(v);
  const LqrSolution s = lqr_solution(v, p);
  if ((s.Ac.eigenvalues().real().array() >= 0.0).any())
    throw ConfigError("harmonic_preview_response: the closed loop A - B K is not stable");
  const C4 Ac = s.Ac.cast<std::complex<double>>();
  const C4 AcT = Ac.transpose();
  const C4 ET = (s.Ac.transpose() * horizon).exp().cast<std::complex<double>>();
  const V4 PG = (s.P * car.G).cast<std::complex<double>>();
  const Eigen::RowVector4cd Bt_R = (car.B.transpose() / s.R).cast<std::complex<double>>();
  const Eigen::RowVector4cd K = s.K.transpose().cast<std::complex<double>>();
  const Eigen::RowVector4cd acc = car.Ca.transpose().cast<std::complex<double>>() - car.Da * K;
  const V4 G = car.G.cast<std::complex<double>>(), B = car.B.cast<std::complex<double>>();
  const C4 I = C4::Identity();
  HarmonicVariances var;
  for (const Harmonic& h : road) {
    const double w = 2.0 * std::numbers::pi * h.frequency;
    const std::complex<double> jw(0.0, w);
    // The preview filter from w = xf' to R^-1 B' r: F(jw) (the road enters as w = jw X_f).
    const std::complex<double> F =
        horizon > 0.0 ? (Bt_R * (AcT + jw * I).partialPivLu().solve((std::exp(jw * horizon) * ET - I) * PG))(0) : 0.0;
    const V4 z = (jw * I - Ac).partialPivLu().solve((G - B * F) * jw);  // per unit X_f
    const std::complex<double> ff = F * jw;
    var.add(h, (acc * z)(0) - car.Da * ff, z(0), z(2), -(K * z)(0) - ff);
  }
  return var.rms(car.tire_load_per_deflection);
}

double lqr_cost(const LqrParams& p, const H2Response& r) {
  // lqr.hpp's J: the acceleration, stroke, tyre-load and force terms.
  const auto sq = [](double x) { return x * x; };
  return sq(r.rms_body_acc) + p.w_stroke * sq(r.rms_stroke / 0.08) + p.w_tire * sq(r.rms_tire_load_ratio) +
         p.w_force * sq(r.rms_force / 1500.0);
}

double h2_preview_cost(const VehicleParams& v, const LqrParams& p, double horizon, double phi, int intervals) {
  check_horizon(horizon);
  const LinearQuarterCar car = linear_quarter_car(v);
  const LqrSolution s = lqr_solution(v, p);
  const Vec4 PG = s.P * car.G;
  double reduction = 0.0;
  if (horizon > 0.0) {
    const int m = std::max(2, intervals + intervals % 2);
    const double h = horizon / m;
    const Mat4 step = (s.Ac.transpose() * h).exp();
    Vec4 y = PG;  // exp(Ac' s) P G
    for (int i = 0; i <= m; ++i) {
      const double g = car.B.dot(y);
      const double f = g * g / s.R;
      reduction += f * (i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0));
      y = step * y;
    }
    reduction *= h / 3.0;
  }
  return phi * (car.G.dot(PG) - reduction);
}

std::unique_ptr<Controller> make_preview_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a,
                                                        int points, int lead, double dt) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  if (lead < 0 || points - lead < 2 || !(dt > 0.0))
    throw ConfigError("controller (lqr): a preview needs two points or more beyond its lead and a period > 0");
  const LqrSolution s = lqr_solution(v, p);
  const StateFeedbackCoeffs<double> law{s.K(0), s.K(1), s.K(2), s.K(3), ForceLoop(a, p.force_bandwidth, p.force_limit).coeffs()};
  std::vector<double> c(static_cast<std::size_t>(lead), 0.0);
  const std::vector<double> ahead = preview_weights(s, linear_quarter_car(v), dt, points - lead);
  c.insert(c.end(), ahead.begin(), ahead.end());
  return std::make_unique<PreviewLqrController>(law, std::move(c));
}

}  // namespace raisc
