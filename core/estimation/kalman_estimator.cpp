#include "core/estimation/kalman_estimator.hpp"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/config/config_error.hpp"

namespace raisc {

void QuarterCarKalman::continuous(const VehicleParams& v, Eigen::Matrix4d& A, Eigen::Vector4d& B, Eigen::Vector4d& G) {
  const double mb = v.sprung_mass, mw = v.unsprung_mass, ks = v.spring_stiffness, c = v.damping, kt = v.tire_stiffness;
  A << 0, 1, 0, -1,                      //
      -ks / mb, -c / mb, 0, c / mb,      //
      0, 0, 0, 1,                        //
      ks / mw, c / mw, -kt / mw, -c / mw;
  B << 0, 1 / mb, 0, -1 / mw;
  G << 0, 0, -1, 0;
}

QuarterCarKalman::QuarterCarKalman(const VehicleParams& v, double T, double phi, const Channels& ch) {
  constexpr int N = kStates;
  Eigen::Matrix4d A4;
  Eigen::Vector4d B4, G4;
  continuous(v, A4, B4, G4);
  Mat A = Mat::Zero();
  A.topLeftCorner<4, 4>() = A4;
  Vec B = Vec::Zero();
  B.head<4>() = B4;
  // Process noise: the road velocity on e, the bias random walks.
  Mat Qc = Mat::Zero();
  Qc(2, 2) = phi;
  const double qb = ch.bias_intensity > 0 ? ch.bias_intensity : 0.0;
  Qc(4, 4) = Qc(5, 5) = qb;
  // Exact discretisation with a zero-order hold on F.
  Eigen::Matrix<double, N + 1, N + 1> M = Eigen::Matrix<double, N + 1, N + 1>::Zero();
  M.topLeftCorner<N, N>() = A * T;
  M.topRightCorner<N, 1>() = B * T;
  const Eigen::Matrix<double, N + 1, N + 1> E = M.exp();
  Ad_ = E.topLeftCorner<N, N>();
  Bd_ = E.topRightCorner<N, 1>();
  // Van Loan: Qd = int_0^T e^{A s} Qc e^{A' s} ds.
  Eigen::Matrix<double, 2 * N, 2 * N> V = Eigen::Matrix<double, 2 * N, 2 * N>::Zero();
  V.topLeftCorner<N, N>() = -A * T;
  V.topRightCorner<N, N>() = Qc * T;
  V.bottomRightCorner<N, N>() = A.transpose() * T;
  const Eigen::Matrix<double, 2 * N, 2 * N> W = V.exp();
  const Mat F22 = W.bottomRightCorner<N, N>();
  Qd_ = F22.transpose() * W.topRightCorner<N, N>();
  Qd_ = 0.5 * (Qd_ + Qd_.transpose());
  // Measurements.
  const int m = int(ch.body_acc) + int(ch.wheel_acc) + int(ch.stroke);
  if (m == 0) throw ConfigError("sensors.estimator = kalman: needs at least one of body_acc, wheel_acc, stroke fitted");
  C_.setZero(m, N);
  D_.setZero(m);
  R_.setZero(m, m);
  int i = 0;
  // An accelerometer measures the derivative of velocity state `v` (row v
  // of A, B) plus its bias state `b`.
  auto accelerometer = [&](int v, int b, double r) {
    C_.row(i).head<4>() = A4.row(v);
    if (qb > 0) C_(i, b) = 1.0;
    D_(i) = B4(v);
    R_(i, i) = r;
    ++i;
  };
  if (ch.body_acc) accelerometer(1, 4, ch.r_body_acc);
  if (ch.wheel_acc) accelerometer(3, 5, ch.r_wheel_acc);
  if (ch.stroke) {
    C_(i, 0) = 1.0;
    R_(i, i) = ch.r_stroke;
  }
  // Without bias states their rows are inert: keep them at zero with a
  // tiny process noise so the Riccati equation stays regular.
  if (qb == 0) Qd_(4, 4) = Qd_(5, 5) = 1e-30;
  // Steady-state a-priori covariance: the filter DARE
  //   X = Ad X Ad' - Ad X C' (C X C' + R)^-1 C X Ad' + Qd
  // by the structure-preserving doubling algorithm (quadratic convergence;
  // the plain recursion needs ~1e5 steps for this car at 5 kHz), then
  // checked by its residual.
  const Mat I = Mat::Identity();
  Mat Ak = Ad_.transpose(), Gk = C_.transpose() * R_.inverse() * C_, Hk = Qd_;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    const Mat Winv = (I + Gk * Hk).inverse();
    const Mat An = Ak * Winv * Ak;
    const Mat Gn = Gk + Ak * Winv * Gk * Ak.transpose();
    const Mat Hn = Hk + Ak.transpose() * Hk * Winv * Ak;
    converged = (Hn - Hk).norm() <= 1e-14 * std::max(1e-300, Hn.norm());
    Ak = An;
    Gk = 0.5 * (Gn + Gn.transpose());
    Hk = 0.5 * (Hn + Hn.transpose());
  }
  Pm_ = Hk;
  const RMat S = C_ * Pm_ * C_.transpose() + R_;
  K_ = Pm_ * C_.transpose() * S.inverse();
  P_ = (I - K_ * C_) * Pm_;
  P_ = 0.5 * (P_ + P_.transpose());
  const Mat residual = Ad_ * P_ * Ad_.transpose() + Qd_ - Pm_;
  if (!converged || !Pm_.allFinite() || residual.norm() > 1e-8 * Pm_.norm())
    throw ConfigError("sensors.estimator = kalman: the steady-state Riccati equation has no solution for this car and "
                      "these sensors");
}

void QuarterCarKalman::update(const YVec& y, double force) {
  const Vec xm = Ad_ * x_ + Bd_ * last_force_;
  const YVec innovation = y - C_ * xm - D_ * force;
  x_ = xm + K_ * innovation;
  last_force_ = force;
}

}  // namespace raisc
