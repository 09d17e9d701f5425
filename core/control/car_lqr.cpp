#include "core/control/car_lqr.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/config/config_error.hpp"
#include "core/signal/wk_weighting.hpp"

namespace raisc {

LinearCar linear_car(const VehicleParams& v) {
  const VehicleLayout l = v.layout;
  if (l == VehicleLayout::quarter)
    throw ConfigError("controller.type = car_lqr: a design of the whole car: set vehicle.layout half or full");
  const int nc = v.corners(), nb = l == VehicleLayout::full ? 3 : 2, n = 2 * nc + 2 * nb;
  const CarBody& b = v.car.body(l);
  LinearCar c;
  c.corners = nc, c.modes = nb;
  c.J = Eigen::MatrixXd::Zero(nc, nb);
  Eigen::VectorXd ks(nc), cp(nc), kt(nc), mw(nc);
  c.tire_load.resize(nc);
  for (int i = 0; i < nc; ++i) {
    const auto p = v.car.position(l, i);
    c.J(i, 0) = 1.0, c.J(i, 1) = p[0];
    if (nb == 3) c.J(i, 2) = p[1];
    const CornerParams& k = v.car.corner(l, i);
    ks(i) = k.spring_stiffness, cp(i) = k.damping, kt(i) = k.tire_stiffness, mw(i) = k.unsprung_mass;
    c.tire_load(i) = k.tire_stiffness / v.corner_car(i).static_tire_load();
  }
  c.P = (c.J.transpose() * c.J).inverse() * c.J.transpose();
  Eigen::MatrixXd ksm = ks.asDiagonal().toDenseMatrix();  // the springs on the strokes, anti-roll bars included
  if (l == VehicleLayout::full)
    for (int i = 0; i < nc; i += 2) {
      const double k = CarParams::is_front(l, i) ? b.anti_roll_front : b.anti_roll_rear;
      ksm(i, i) += k, ksm(i + 1, i + 1) += k, ksm(i, i + 1) -= k, ksm(i + 1, i) -= k;
    }
  Eigen::VectorXd mb(nb);
  mb(0) = b.sprung_mass, mb(1) = b.pitch_inertia;
  if (nb == 3) mb(2) = b.roll_inertia;
  const Eigen::MatrixXd inv_mb = mb.cwiseInverse().asDiagonal(), inv_mw = mw.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd Cs = cp.asDiagonal(), Kt = kt.asDiagonal(), I = Eigen::MatrixXd::Identity(nc, nc);
  // Blocks of x = [d, m, v_b, v_w]: offsets.
  const int D = 0, M = nc, VB = nc + nb, VW = nc + 2 * nb;
  c.A = Eigen::MatrixXd::Zero(n, n);
  c.B = Eigen::MatrixXd::Zero(n, nc);
  c.G = Eigen::MatrixXd::Zero(n, nc);
  c.A.block(D, VB, nc, nb) = c.J;  // d' = J v_b - v_w
  c.A.block(D, VW, nc, nc) = -I;
  c.A.block(M, VB, nb, nb) = Eigen::MatrixXd::Identity(nb, nb);  // m' = v_b - P x_r'
  c.G.block(M, 0, nb, nc) = -c.P;
  // The suspension force on the body at each corner, F_s = K_s d + C_s d'; the body: v_b' = M_b^-1 J' (F - F_s).
  Eigen::MatrixXd fs_x = Eigen::MatrixXd::Zero(nc, n);
  fs_x.block(0, D, nc, nc) = ksm;
  fs_x.block(0, VB, nc, nb) = Cs * c.J;
  fs_x.block(0, VW, nc, nc) = -Cs;
  c.acc_x = -inv_mb * c.J.transpose() * fs_x;
  c.acc_f = inv_mb * c.J.transpose();
  c.A.block(VB, 0, nb, n) = c.acc_x;
  c.B.block(VB, 0, nb, nc) = c.acc_f;
  // The wheels: m_w v_w' = F_s - F - K_t e, e = J m - d.
  c.tire_x = Eigen::MatrixXd::Zero(nc, n);
  c.tire_x.block(0, M, nc, nb) = c.J;
  c.tire_x.block(0, D, nc, nc) = -I;
  c.A.block(VW, 0, nc, n) = inv_mw * (fs_x - Kt * c.tire_x);
  c.B.block(VW, 0, nc, nc) = -inv_mw;
  return c;
}

Eigen::MatrixXd car_lqr_gain(const VehicleParams& v, const LqrParams& p) {
  const LinearCar c = linear_car(v);
  const int n = c.size(), nc = c.corners, nb = c.modes;
  // The accelerations weighted as the vibration total value weighs them.
  Eigen::VectorXd wa(nb);
  wa(0) = 1.0, wa(1) = kIsoPitchFactor * kIsoPitchFactor;
  if (nb == 3) wa(2) = kIsoRollFactor * kIsoRollFactor;
  const Eigen::MatrixXd Wa = wa.asDiagonal();
  Eigen::MatrixXd Q = c.acc_x.transpose() * Wa * c.acc_x;
  Q.block(0, 0, nc, nc) += (p.w_stroke / (0.08 * 0.08)) * Eigen::MatrixXd::Identity(nc, nc);
  const Eigen::MatrixXd sc_x = c.tire_load.asDiagonal() * c.tire_x;  // S_c per state
  Q += p.w_tire * sc_x.transpose() * sc_x;
  const Eigen::MatrixXd Nx = c.acc_x.transpose() * Wa * c.acc_f;
  const Eigen::MatrixXd R = c.acc_f.transpose() * Wa * c.acc_f +
                            (p.w_force / (1500.0 * 1500.0)) * Eigen::MatrixXd::Identity(nc, nc);
  const Eigen::MatrixXd Ri = R.inverse();
  // The cross term removed, the stable invariant subspace of the Hamiltonian.
  const Eigen::MatrixXd Ab = c.A - c.B * Ri * Nx.transpose();
  const Eigen::MatrixXd Qb = Q - Nx * Ri * Nx.transpose();
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << Ab, -c.B * Ri * c.B.transpose(), -Qb, -Ab.transpose();
  Eigen::EigenSolver<Eigen::MatrixXd> es(H);
  if (es.info() != Eigen::Success) throw ConfigError("controller (car_lqr): Hamiltonian eigen-decomposition failed");
  Eigen::MatrixXcd X(2 * n, n);
  int k = 0;
  for (int i = 0; i < 2 * n && k < n; ++i)
    if (es.eigenvalues()(i).real() < 0.0) X.col(k++) = es.eigenvectors().col(i);
  if (k != n) throw ConfigError("controller (car_lqr): no stabilising Riccati solution for these weights");
  const Eigen::MatrixXd Pr = (X.bottomRows(n) * X.topRows(n).inverse()).real();
  const Eigen::MatrixXd K = Ri * (c.B.transpose() * Pr + Nx.transpose());
  if (!K.allFinite()) throw ConfigError("controller (car_lqr): Riccati solution is not finite");
  return K;
}

CarRms car_state_feedback_rms(const VehicleParams& v, const Eigen::MatrixXd& k, const std::vector<Harmonic>& road,
                              const std::vector<double>& lead) {
  using C = std::complex<double>;
  const LinearCar c = linear_car(v);
  const int n = c.size(), nc = c.corners, nb = c.modes;
  const Eigen::MatrixXd acl = c.A - c.B * k;
  if ((acl.eigenvalues().real().array() >= 0.0).any())
    throw ConfigError("car_state_feedback_rms: the closed loop A - B K is not stable");
  const Eigen::MatrixXd acc = c.acc_x - c.acc_f * k;  // the body's modal accelerations per state
  double h2 = 0, p2 = 0, r2 = 0;
  std::vector<double> s2(static_cast<std::size_t>(nc)), t2 = s2, f2 = s2;
  for (const Harmonic& hk : road) {
    const double w = 2.0 * std::numbers::pi * hk.frequency;
    Eigen::VectorXcd rv(nc), xr(nc);
    for (int i = 0; i < nc; ++i) {
      xr(i) = std::exp(C(0.0, w * lead[static_cast<std::size_t>(i)]));
      rv(i) = C(0.0, w) * xr(i);  // the road velocity per unit amplitude
    }
    const Eigen::MatrixXcd m = C(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - acl.cast<C>();
    const Eigen::VectorXcd x = m.partialPivLu().solve(c.G.cast<C>() * rv);
    const double a2 = 0.5 * hk.amplitude * hk.amplitude;
    const Eigen::VectorXcd a = acc.cast<C>() * x;
    h2 += std::norm(a(0)) * a2, p2 += std::norm(a(1)) * a2;
    if (nb == 3) r2 += std::norm(a(2)) * a2;
    const Eigen::VectorXcd f = -(k.cast<C>() * x);
    const Eigen::VectorXcd e = c.tire_x.cast<C>() * x;
    for (int i = 0; i < nc; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      s2[ui] += std::norm(x(i)) * a2;
      t2[ui] += std::norm(e(i)) * a2;
      f2[ui] += std::norm(f(i)) * a2;
    }
  }
  CarRms out;
  out.heave_acc = std::sqrt(h2), out.pitch_acc = std::sqrt(p2), out.roll_acc = std::sqrt(r2);
  for (int i = 0; i < nc; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    out.stroke.push_back(std::sqrt(s2[ui]));
    out.tire_load_ratio.push_back(c.tire_load(i) * std::sqrt(t2[ui]));
    out.force.push_back(std::sqrt(f2[ui]));
  }
  return out;
}

std::unique_ptr<Controller> make_car_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  const LinearCar c = linear_car(v);
  const Eigen::MatrixXd k = car_lqr_gain(v, p);
  std::vector<double> kv, pv;
  for (int i = 0; i < k.rows(); ++i)
    for (int j = 0; j < k.cols(); ++j) kv.push_back(k(i, j));
  for (int r = 0; r < c.P.rows(); ++r)
    for (int i = 0; i < c.P.cols(); ++i) pv.push_back(c.P(r, i));
  return std::make_unique<CarLqrController>(c.corners, c.modes, std::move(kv), std::move(pv),
                                            ForceLoop(a, p.force_bandwidth, p.force_limit).coeffs());
}

}  // namespace raisc
