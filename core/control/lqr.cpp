#include "core/control/lqr.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

const std::vector<GainRange>& LqrParams::gain_ranges() {
  static const std::vector<GainRange> r = {{"w_stroke", 0.0, 1000.0, "LQR stroke weight range"},
                                           {"w_tire", 0.0, 1000.0, "LQR tyre-load weight range"},
                                           {"w_force", 1e-3, 1000.0, "LQR force weight range"}};
  return r;
}

void LqrParams::describe(FieldRegistry& r, const std::string& p) {
  r.number(p + "w_stroke", w_stroke, "-", "weight on (stroke/0.08 m)^2 (tuned, [0, 1000])");
  r.number(p + "w_tire", w_tire, "-", "weight on S_c^2 (tuned, [0, 1000])");
  r.number(p + "w_force", w_force, "-", "weight on (F/1500 N)^2 (tuned, [1e-3, 1000])");
  ForceLoopParams::describe(r, p);
}

std::string LqrParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  return ForceLoopParams::validate();
}

LinearQuarterCar linear_quarter_car(const VehicleParams& v) {
  const double mb = v.sprung_mass, mw = v.unsprung_mass, ks = v.spring_stiffness, cp = v.damping,
               kt = v.tire_stiffness;
  LinearQuarterCar c;
  c.A << 0, 1, 0, -1,                        // x1' = xb' - xw'
      -ks / mb, -cp / mb, 0, cp / mb,        // xb''
      0, 0, 0, 1,                            // (x_w - x_f)' = xw' - xf'
      ks / mw, cp / mw, -kt / mw, -cp / mw;  // xw''
  c.B << 0, 1 / mb, 0, -1 / mw;
  c.G << 0, 0, -1, 0;
  c.Ca << -ks / mb, -cp / mb, 0, cp / mb;
  c.Da = 1 / mb;
  c.tire_load_per_deflection = kt / v.static_tire_load();
  return c;
}

Eigen::Matrix4d lyapunov(const Eigen::Matrix4d& Acl, const Eigen::Matrix4d& W) {
  // vec(Acl P + P Acl') = (I (x) Acl + Acl (x) I) vec(P), column-major vec.
  Eigen::Matrix<double, 16, 16> L = Eigen::Matrix<double, 16, 16>::Zero();
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  for (int j = 0; j < 4; ++j) L.block<4, 4>(4 * j, 4 * j) += Acl;  // I (x) Acl
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) L.block<4, 4>(4 * i, 4 * j) += Acl(i, j) * I;  // Acl (x) I
  const Eigen::Matrix<double, 16, 1> w = Eigen::Map<const Eigen::Matrix<double, 16, 1>>(W.data());
  const Eigen::Matrix<double, 16, 1> p = L.fullPivLu().solve(-w);
  Eigen::Matrix4d P = Eigen::Map<const Eigen::Matrix4d>(p.data());
  return 0.5 * (P + P.transpose());
}

H2Response h2_response(const VehicleParams& v, const std::array<double, 4>& k, double phi) {
  const LinearQuarterCar c = linear_quarter_car(v);
  const Eigen::Vector4d K(k[0], k[1], k[2], k[3]);
  const Eigen::Matrix4d Acl = c.A - c.B * K.transpose();
  if ((Acl.eigenvalues().real().array() >= 0.0).any())
    throw ConfigError("h2_response: the closed loop A - B K is not stable");
  const Eigen::Matrix4d P = lyapunov(Acl, phi * c.G * c.G.transpose());
  const Eigen::RowVector4d acc = c.Ca.transpose() - c.Da * K.transpose();
  H2Response r;
  r.rms_body_acc = std::sqrt(std::max(0.0, (acc * P * acc.transpose())(0, 0)));
  r.rms_stroke = std::sqrt(std::max(0.0, P(0, 0)));
  r.rms_tire_load_ratio = c.tire_load_per_deflection * std::sqrt(std::max(0.0, P(2, 2)));
  r.rms_force = std::sqrt(std::max(0.0, (K.transpose() * P * K)(0, 0)));
  return r;
}

H2Response harmonic_response(const VehicleParams& v, const std::array<double, 4>& k, const std::vector<Harmonic>& road) {
  const LinearQuarterCar c = linear_quarter_car(v);
  const Eigen::Vector4d K(k[0], k[1], k[2], k[3]);
  const Eigen::Matrix4d Acl = c.A - c.B * K.transpose();
  if ((Acl.eigenvalues().real().array() >= 0.0).any())
    throw ConfigError("harmonic_response: the closed loop A - B K is not stable");
  const Eigen::RowVector4d acc = c.Ca.transpose() - c.Da * K.transpose();
  HarmonicVariances var;
  for (const Harmonic& h : road) {
    const double w = 2.0 * std::numbers::pi * h.frequency;
    const std::complex<double> jw(0.0, w);
    const Eigen::Matrix4cd M = jw * Eigen::Matrix4cd::Identity() - Acl.cast<std::complex<double>>();
    const Eigen::Vector4cd z = M.partialPivLu().solve(c.G.cast<std::complex<double>>() * jw);  // per unit X_f
    var.add(h, (acc.cast<std::complex<double>>() * z)(0), z(0), z(2), (K.transpose().cast<std::complex<double>>() * z)(0));
  }
  return var.rms(c.tire_load_per_deflection);
}

void HarmonicVariances::add(const Harmonic& h, std::complex<double> a, std::complex<double> s, std::complex<double> t,
                            std::complex<double> f) {
  const double a2 = 0.5 * h.amplitude * h.amplitude;
  acc += std::norm(a) * a2;
  stroke += std::norm(s) * a2;
  tire_deflection += std::norm(t) * a2;
  force += std::norm(f) * a2;
}

H2Response HarmonicVariances::rms(double tire_load_per_deflection) const {
  H2Response r;
  r.rms_body_acc = std::sqrt(acc);
  r.rms_stroke = std::sqrt(stroke);
  r.rms_tire_load_ratio = tire_load_per_deflection * std::sqrt(tire_deflection);
  r.rms_force = std::sqrt(force);
  return r;
}

LqrSolution lqr_solution(const VehicleParams& v, const LqrParams& p) {
  using Mat = Eigen::Matrix4d;
  using Vec = Eigen::Vector4d;
  const LinearQuarterCar c = linear_quarter_car(v);
  const Mat& A = c.A;
  const Vec& B = c.B;
  const Vec& Ca = c.Ca;
  const double Da = c.Da;
  const double kt_fst = c.tire_load_per_deflection;
  Mat Q = Ca * Ca.transpose();
  Q(0, 0) += p.w_stroke / (0.08 * 0.08);
  Q(2, 2) += p.w_tire * kt_fst * kt_fst;
  const Vec N = Ca * Da;
  const double R = Da * Da + p.w_force / (1500.0 * 1500.0);
  // Remove the cross term: Abar = A - B R^-1 N^T, Qbar = Q - N R^-1 N^T.
  const Mat Ab = A - B * N.transpose() / R;
  const Mat Qb = Q - N * N.transpose() / R;
  Eigen::Matrix<double, 8, 8> H;
  H << Ab, -B * B.transpose() / R, -Qb, -Ab.transpose();
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(H);
  if (es.info() != Eigen::Success) throw ConfigError("controller (lqr): Hamiltonian eigen-decomposition failed");
  Eigen::Matrix<std::complex<double>, 8, 4> X;
  int k = 0;
  for (int i = 0; i < 8 && k < 4; ++i)
    if (es.eigenvalues()(i).real() < 0.0) X.col(k++) = es.eigenvectors().col(i);
  if (k != 4) throw ConfigError("controller (lqr): no stabilising Riccati solution for these weights");
  const Eigen::Matrix4cd X1 = X.topRows<4>(), X2 = X.bottomRows<4>();
  const Mat P = (X2 * X1.inverse()).real();
  const Vec K = (B.transpose() * P + N.transpose()) / R;
  if (!K.allFinite()) throw ConfigError("controller (lqr): Riccati solution is not finite");
  return {Q, P, A - B * K.transpose(), N, K, R};
}

std::array<double, 4> lqr_gain(const VehicleParams& v, const LqrParams& p) {
  const Eigen::Vector4d K = lqr_solution(v, p).K;
  return {K(0), K(1), K(2), K(3)};
}

std::unique_ptr<Controller> make_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  const std::array<double, 4> k = lqr_gain(v, p);
  const StateFeedbackCoeffs<double> law{k[0], k[1], k[2], k[3], ForceLoop(a, p.force_bandwidth, p.force_limit).coeffs()};
  return std::make_unique<LawController<StateFeedbackLaw>>("lqr", law);
}

}  // namespace raisc
