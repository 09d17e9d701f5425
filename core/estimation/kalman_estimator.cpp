#include "core/estimation/kalman_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/config/config_error.hpp"

namespace raisc {

namespace {

/// The passive car's continuous model on [d, v_b, e, v_w] and the force's
/// column B (eq 1-2 linearised).
void passive_car(const VehicleParams& v, Eigen::Matrix4d& A, Eigen::Vector4d& B) {
  const double mb = v.sprung_mass, mw = v.unsprung_mass, ks = v.spring_stiffness, c = v.damping, kt = v.tire_stiffness;
  A << 0, 1, 0, -1,                      //
      -ks / mb, -c / mb, 0, c / mb,      //
      0, 0, 0, 1,                        //
      ks / mw, c / mw, -kt / mw, -c / mw;
  B << 0, 1 / mb, 0, -1 / mw;
}

}  // namespace

QuarterCarKalman::QuarterCarKalman(const VehicleParams& v, double T, double phi, const Channels& ch,
                                   const ActuatorParams* actuator) {
  const auto& sn = ch.sensor;
  std::array<int, kChannels> bias_at, lp_at;  // state index of each channel's offset / low-pass, -1: none
  bias_at.fill(-1);
  lp_at.fill(-1);
  // State layout: the physical states, then an offset state per fitted
  // channel that has one, then a low-pass state per filtered channel.
  int n = kPhysical, m = 0;
  for (int c = 0; c < kChannels; ++c)
    if (sn[c].fitted) {
      ++m;
      if (sn[c].bias_intensity > 0) bias_at[c] = n++;
    }
  const int np = n;
  for (int c = 0; c < kChannels; ++c)
    if (sn[c].fitted && sn[c].alpha < 1.0) lp_at[c] = n++;
  if (m == 0) throw ConfigError("sensors.estimator = kalman: needs at least one sensor fitted");

  // Continuous model of p = [d, v_b, e, v_w, F, offsets].
  Eigen::Matrix4d A4;
  Eigen::Vector4d B4;
  passive_car(v, A4, B4);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(np, np), Qc = Eigen::MatrixXd::Zero(np, np);
  A.topLeftCorner<4, 4>() = A4;
  A.block<4, 1>(0, kF) = B4;
  if (actuator) {  // eq (6): F' = -C_tp alpha F - A_p^2 alpha (v_b - v_w) + q
    const double hyd = actuator->piston_area * actuator->piston_area * actuator->alpha;
    A(kF, kF) = -actuator->leakage * actuator->alpha;
    A(kF, kVb) = -hyd;
    A(kF, kVw) = hyd;
  }
  Qc(kE, kE) = phi;
  Qc(kF, kF) = ch.force_intensity;
  for (int c = 0; c < kChannels; ++c)
    if (bias_at[c] >= 0) Qc(bias_at[c], bias_at[c]) = sn[c].bias_intensity;
  // Exact discretisation, zero-order hold on q; Van Loan: Qp = int_0^T
  // e^{A s} Qc e^{A' s} ds.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(np + 1, np + 1);
  M.topLeftCorner(np, np) = A * T;
  if (actuator) M(kF, np) = T;
  const Eigen::MatrixXd E = M.exp();
  const Eigen::MatrixXd Ap = E.topLeftCorner(np, np);
  const Eigen::VectorXd Bp = E.topRightCorner(np, 1);
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(2 * np, 2 * np);
  V.topLeftCorner(np, np) = -A * T;
  V.topRightCorner(np, np) = Qc * T;
  V.bottomRightCorner(np, np) = A.transpose() * T;
  const Eigen::MatrixXd W = V.exp();
  Eigen::MatrixXd Qp = W.bottomRightCorner(np, np).transpose() * W.topRightCorner(np, np);
  Qp = 0.5 * (Qp + Qp.transpose());

  // Each channel's true value h_c(p).
  auto truth = [&](int c) {
    Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(np);
    if (c == body_acc) h = A.row(kVb);
    if (c == wheel_acc) h = A.row(kVw);
    if (c == stroke) h(kD) = 1.0;
    if (c == force) h(kF) = 1.0;
    return h;
  };
  // Sensor low-pass states: l_k = (1 - alpha) l_{k-1} + alpha h (Ap p_{k-1} + w_k).
  Eigen::MatrixXd Ad = Eigen::MatrixXd::Zero(n, n), G = Eigen::MatrixXd::Zero(n, np);
  Eigen::VectorXd Bd = Eigen::VectorXd::Zero(n);
  Ad.topLeftCorner(np, np) = Ap;
  Bd.head(np) = Bp;
  G.topLeftCorner(np, np).setIdentity();
  for (int c = 0; c < kChannels; ++c)
    if (lp_at[c] >= 0) {
      const Eigen::RowVectorXd h = truth(c);
      Ad.block(lp_at[c], 0, 1, np) = sn[c].alpha * h * Ap;
      Ad(lp_at[c], lp_at[c]) = 1.0 - sn[c].alpha;
      Bd(lp_at[c]) = sn[c].alpha * h.dot(Bp);
      G.block(lp_at[c], 0, 1, np) = sn[c].alpha * h;
    }
  Ad_ = Ad;
  Bd_ = Bd;
  Qd_ = G * Qp * G.transpose();
  Qd_ = 0.5 * (Qd_ + Qd_.transpose());
  // Readings: the low-pass state (or the true value) plus the offset.
  C_.setZero(m, n);
  R_.setZero(m, m);
  for (int c = 0, i = 0; c < kChannels; ++c) {
    if (!sn[c].fitted) continue;
    if (lp_at[c] >= 0) C_(i, lp_at[c]) = 1.0;
    else C_.block(i, 0, 1, np) = truth(c);
    if (bias_at[c] >= 0) C_(i, bias_at[c]) += 1.0;
    R_(i, i) = sn[c].variance;
    ++i;
  }
  // Steady-state a-priori covariance: the filter DARE
  //   X = Ad X Ad' - Ad X C' (C X C' + R)^-1 C X Ad' + Qd
  // by the structure-preserving doubling algorithm (quadratic convergence;
  // the plain recursion needs ~1e5 steps for this car at 5 kHz), then
  // checked by its residual.
  const Mat I = Mat::Identity(n, n);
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
  const KMat PCt = Pm_ * C_.transpose();
  const RMat S = C_ * PCt + R_;
  K_ = PCt * S.inverse();
  P_ = (I - K_ * C_) * Pm_;
  P_ = 0.5 * (P_ + P_.transpose());
  const Mat residual = Ad_ * P_ * Ad_.transpose() + Qd_ - Pm_;
  if (!converged || !Pm_.allFinite() || residual.norm() > 1e-8 * Pm_.norm())
    throw ConfigError("sensors.estimator = kalman: the steady-state Riccati equation has no solution for this car and "
                      "these sensors");
  const Mat IKC = I - K_ * C_;
  const Mat F = IKC * Ad_;
  const Vec g = IKC * Bd_;
  step_.n = n;
  step_.m = m;
  for (int i = 0; i < n; ++i) {
    step_.g[i] = g(i);
    for (int j = 0; j < n; ++j) step_.F[j][i] = F(i, j);
    for (int c = 0; c < m; ++c) step_.K[c][i] = K_(i, c);
  }

  // Transport delay: the filter runs D samples behind (header).
  for (int c = 0; c < kChannels; ++c)
    if (sn[c].fitted) {
      if (sn[c].delay < 0) throw ConfigError("kalman: a sensor's delay must be >= 0 controller periods");
      delay_ = std::max(delay_, sn[c].delay);
    }
  if (delay_ > 0) {
    predict_.n = n;
    for (int i = 0; i < n; ++i) {
      predict_.b[i] = Bd_(i);
      for (int j = 0; j < n; ++j) predict_.A[j][i] = Ad_(i, j);
    }
    q_ring_.assign(static_cast<std::size_t>(delay_) + 1, 0.0);
    for (int c = 0, i = 0; c < kChannels; ++c)
      if (sn[c].fitted) hold_[static_cast<std::size_t>(i++)].ring.resize(static_cast<std::size_t>(delay_ - sn[c].delay) + 1);
  }
}

void QuarterCarKalman::update_delayed(const YVec& y, double q) {
  const int m = step_.m;
  if (!primed_) {  // the first readings stand for the ones before them, as in the sensor bank
    for (int i = 0; i < m; ++i) hold_[static_cast<std::size_t>(i)].ring.assign(hold_[static_cast<std::size_t>(i)].ring.size(), y(i));
    primed_ = true;
  }
  double yd[kChannels];
  for (int i = 0; i < m; ++i) {
    Hold& h = hold_[static_cast<std::size_t>(i)];
    h.ring[h.head] = y(i);
    if (++h.head == h.ring.size()) h.head = 0;
    yd[i] = h.ring[h.head];  // written D - d_c samples ago
  }
  // The inputs of periods k-D-1 .. k-1; the oldest drives the filter's own step.
  const std::size_t nq = q_ring_.size();
  q_ring_[q_head_] = q;
  if (++q_head_ == nq) q_head_ = 0;
  step(step_, x_, fx_, yd, q_ring_[q_head_]);
  std::memcpy(xp_, x_, sizeof xp_);
  for (std::size_t j = 1; j < nq; ++j) predict(predict_, xp_, q_ring_[(q_head_ + j) % nq]);
}

}  // namespace raisc
