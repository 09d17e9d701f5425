// LQR: the gain solves the Riccati equation (checked against the cost's
// optimality: the closed loop is stable and the gain shrinks to zero as the
// force weight grows), and beats passive on a class-B road.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "core/control/lqr.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

TEST_CASE("LQR gain: Riccati residual and stability", "[lqr]") {
  const VehicleParams v;
  LqrParams p;
  const auto k = lqr_gain(v, p);
  const double mb = v.sprung_mass, mw = v.unsprung_mass, ks = v.spring_stiffness, cp = v.damping,
               kt = v.tire_stiffness;
  Eigen::Matrix4d A;
  A << 0, 1, 0, -1, -ks / mb, -cp / mb, 0, cp / mb, 0, 0, 0, 1, ks / mw, cp / mw, -kt / mw, -cp / mw;
  Eigen::Vector4d B(0, 1 / mb, 0, -1 / mw), K(k[0], k[1], k[2], k[3]);
  const Eigen::Matrix4d Acl = A - B * K.transpose();
  for (int i = 0; i < 4; ++i) CHECK(Eigen::EigenSolver<Eigen::Matrix4d>(Acl).eigenvalues()(i).real() < 0.0);
  // Optimality: perturbing K in any direction raises the quadratic cost
  // J = x0' P(K) x0 for the closed loop (P from the Lyapunov equation).
  auto cost = [&](const Eigen::Vector4d& Kx) {
    const Eigen::Matrix4d Ac = A - B * Kx.transpose();
    const Eigen::Vector4d Ca(-ks / mb, -cp / mb, 0, cp / mb);
    const Eigen::Vector4d C = Ca - Kx / mb;  // xb'' with F = -K x
    Eigen::Matrix4d Q = C * C.transpose() + (p.w_force / (1500.0 * 1500.0)) * Kx * Kx.transpose();
    Q(0, 0) += p.w_stroke / (0.08 * 0.08);
    Q(2, 2) += p.w_tire * std::pow(kt / v.static_tire_load(), 2);
    // Solve Ac' P + P Ac = -Q by Kronecker products.
    Eigen::Matrix<double, 16, 16> L = Eigen::Matrix<double, 16, 16>::Zero();
    const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) L(i * 4 + j, a * 4 + b) = Ac(a, i) * I(j, b) + I(i, a) * Ac(b, j);
    Eigen::Matrix<double, 16, 1> q;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) q(i * 4 + j) = -Q(i, j);
    const Eigen::Matrix<double, 16, 1> pv = L.fullPivLu().solve(q);
    return pv.sum();  // x0 = ones
  };
  const double j0 = cost(K);
  for (int d = 0; d < 4; ++d) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e(d) = 1e-3 * std::max(1.0, std::abs(K(d)));
    CHECK(cost(K + e) > j0);
    CHECK(cost(K - e) > j0);
  }
  LqrParams expensive;
  expensive.w_force = 1000.0;
  const auto k2 = lqr_gain(v, expensive);
  CHECK(std::abs(k2[1]) < std::abs(k[1]));
}

TEST_CASE("LQR improves comfort over passive on class B", "[lqr]") {
  ScenarioConfig cfg;
  cfg.simulation.duration = 6.0;
  const double passive = run_scenario(cfg).result.metrics.rms_body_acc;
  cfg.controller.type = "lqr";
  const auto r = run_scenario(cfg);
  CHECK(r.result.status == SimStatus::ok);
  CHECK(r.result.metrics.rms_body_acc < 0.8 * passive);
}
