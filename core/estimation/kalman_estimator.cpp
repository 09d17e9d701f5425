#include "core/estimation/kalman_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>
#include <vector>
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

using Mat = QuarterCarKalman::Mat;

/// The triple (A, G, H) stands for the map X -> H + A' X (I + G X)^-1 A;
/// one filter step (prior to prior) is (Ad', C' R^-1 C, Qd). Map 1 then
/// map 2 is (A1 W A2, G1 + A1 W G2 A1', H2 + A2' H1 W A2), W = (I + G2 H1)^-1
/// (G and H kept symmetric).
struct Triple {
  Mat A, G, H;
};

Triple compose(const Triple& t1, const Triple& t2) {
  const Mat I = Mat::Identity(t1.A.rows(), t1.A.cols());
  const Mat W = (I + t2.G * t1.H).inverse();
  const Mat An = t1.A * W * t2.A;
  const Mat Gn = t1.G + t1.A * W * t2.G * t1.A.transpose();
  const Mat Hn = t2.H + t2.A.transpose() * t1.H * W * t2.A;
  return Triple{An, 0.5 * (Gn + Gn.transpose()), 0.5 * (Hn + Hn.transpose())};
}

/// The doubling composes a map with itself until H, the map of X = 0, is
/// its fixed point; throws ConfigError(no_solution) when it does not settle.
Mat doubling(Triple t, const std::string& no_solution) {
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    Triple n2 = compose(t, t);
    converged = (n2.H - t.H).norm() <= 1e-14 * std::max(1e-300, n2.H.norm());
    t = std::move(n2);
  }
  if (!converged || !t.H.allFinite()) throw ConfigError(no_solution);
  return t.H;
}

/// The steady-state a-priori covariance X of the filter DARE
///   X = Ad X Ad' - Ad X C' (C X C' + R)^-1 C X Ad' + Qd
/// by the structure-preserving doubling algorithm (quadratic convergence;
/// the plain recursion needs ~1e5 steps for this car at 5 kHz), checked by
/// its residual.
Mat filter_dare(const Mat& Ad, const QuarterCarKalman::CMat& C, const QuarterCarKalman::RMat& R, const Mat& Qd,
                const std::string& no_solution) {
  const Mat I = Mat::Identity(Ad.rows(), Ad.cols());
  const Mat Hk = doubling({Ad.transpose(), C.transpose() * R.inverse() * C, Qd}, no_solution);
  const QuarterCarKalman::KMat PCt = Hk * C.transpose();
  const Mat Pp = (I - PCt * (C * PCt + R).inverse() * C) * Hk;
  const Mat residual = Ad * Pp * Ad.transpose() + Qd - Hk;
  if (residual.norm() > 1e-8 * Hk.norm()) throw ConfigError(no_solution);
  return Hk;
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
  // Steady-state a-priori covariance (filter_dare).
  const Mat I = Mat::Identity(n, n);
  const std::string no_solution =
      "sensors.estimator = kalman: the steady-state Riccati equation has no solution for this car and these sensors";
  auto dare = [&](const RMat& R) { return filter_dare(Ad_, C_, R, Qd_, no_solution); };
  auto to_step = [&](const KMat& K) {
    const Mat IKC = I - K * C_;
    const Mat F = IKC * Ad_;
    const Vec g = IKC * Bd_;
    Step st;
    st.n = n;
    st.m = m;
    for (int i = 0; i < n; ++i) {
      st.g[i] = g(i);
      for (int j = 0; j < n; ++j) st.F[j][i] = F(i, j);
      for (int c = 0; c < m; ++c) st.K[c][i] = K(i, c);
    }
    return st;
  };
  // Transport delay and own rates, by reading index.
  std::array<int, kChannels> delay_of{}, hold_of{};
  for (int c = 0, i = 0; c < kChannels; ++c)
    if (sn[c].fitted) {
      if (sn[c].delay < 0 || sn[c].hold < 1)
        throw ConfigError("kalman: a sensor's delay must be >= 0 and its hold >= 1 controller periods");
      delay_of[static_cast<std::size_t>(i)] = sn[c].delay;
      hold_of[static_cast<std::size_t>(i)] = sn[c].hold;
      delay_ = std::max(delay_, sn[c].delay);
      ++i;
    }
  long period = 1;
  for (int i = 0; i < m; ++i) {
    period = std::lcm(period, static_cast<long>(hold_of[static_cast<std::size_t>(i)]));
    if (period > kMaxPhases)
      throw ConfigError("kalman: the sensors' new readings repeat only every " + std::to_string(period) +
                        " or more controller periods, more than " + std::to_string(kMaxPhases) +
                        " (SensorSuite::validate refuses this at load)");
  }
  if (period == 1) {
    Pm_ = dare(R_);
    const KMat PCt = Pm_ * C_.transpose();
    const RMat S = C_ * PCt + R_;
    K_ = PCt * S.inverse();
    P_ = (I - K_ * C_) * Pm_;
    P_ = 0.5 * (P_ + P_.transpose());
    step_ = to_step(K_);
  } else {
    // Phase j (update number mod P) sees reading i fresh when the bank made a
    // new one D - d_i samples earlier (it does at its samples 0, h_i, 2 h_i, ...).
    auto fresh = [&](int i, long j) {
      const long h = hold_of[static_cast<std::size_t>(i)], e = delay_ - delay_of[static_cast<std::size_t>(i)];
      return ((j - e) % h + h) % h == 0;
    };
    // The fresh rows of phase j: C_f, R_f; its step's triple (Ad', C_f' R_f^-1 C_f, Qd).
    auto info = [&](long j) {
      Mat G = Mat::Zero(n, n);
      for (int i = 0; i < m; ++i)
        if (fresh(i, j)) G += C_.row(i).transpose() * C_.row(i) / R_(i, i);
      return G;
    };
    // One period's map, phase 0's step first.
    Triple period_map{Ad_.transpose(), info(0), Qd_};
    for (long j = 1; j < period; ++j) period_map = compose(period_map, {Ad_.transpose(), info(j), Qd_});
    const Mat Pm0 = doubling(period_map, no_solution);  // the prior at phase 0 that one period maps to itself
    // Each phase's gain along that period, and the check that it closes.
    Mat Pm = Pm0, P0;
    std::vector<KMat> K(static_cast<std::size_t>(period));
    for (long j = 0; j < period; ++j) {
      KMat Kj = KMat::Zero(n, m);
      std::vector<int> f;
      for (int i = 0; i < m; ++i)
        if (fresh(i, j)) f.push_back(i);
      Mat Pj = Pm;
      if (!f.empty()) {
        const int mf = static_cast<int>(f.size());
        Eigen::MatrixXd Cf(mf, n), Rf = Eigen::MatrixXd::Zero(mf, mf);
        for (int a = 0; a < mf; ++a) {
          Cf.row(a) = C_.row(f[static_cast<std::size_t>(a)]);
          Rf(a, a) = R_(f[static_cast<std::size_t>(a)], f[static_cast<std::size_t>(a)]);
        }
        const Eigen::MatrixXd Kf = Pm * Cf.transpose() * (Cf * Pm * Cf.transpose() + Rf).inverse();
        for (int a = 0; a < mf; ++a) Kj.col(f[static_cast<std::size_t>(a)]) = Kf.col(a);
        Pj = (I - Kj * C_) * Pm;
        Pj = 0.5 * (Pj + Pj.transpose());
      }
      if (j == 0) P0 = Pj;
      K[static_cast<std::size_t>(j)] = Kj;
      Pm = Ad_ * Pj * Ad_.transpose() + Qd_;
      Pm = 0.5 * (Pm + Pm.transpose());
    }
    if (!Pm.allFinite() || (Pm - Pm0).norm() > 1e-8 * Pm0.norm())
      throw ConfigError(no_solution + " (with the sensors' own rates: the periodic recursion does not close)");
    Pm_ = Pm0;
    P_ = P0;
    K_ = K[0];
    for (const KMat& Kj : K) phases_.push_back(to_step(Kj));
    step_ = phases_[0];
  }

  // Transport delay: the filter runs D samples behind (header).
  if (delay_ > 0) {
    predict_.n = n;
    for (int i = 0; i < n; ++i) {
      predict_.b[i] = Bd_(i);
      for (int j = 0; j < n; ++j) predict_.A[j][i] = Ad_(i, j);
    }
    for (int c = 0, i = 0; c < kChannels; ++c)
      if (sn[c].fitted) held_back_[static_cast<std::size_t>(i++)] = delay_ - sn[c].delay;
  }
  run_ = Recursion<double>(*this);
}

}  // namespace raisc
