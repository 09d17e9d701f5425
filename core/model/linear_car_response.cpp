#include "core/model/linear_car_response.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>

#include "core/config/config_error.hpp"
#include "core/signal/wk_weighting.hpp"

namespace raisc {

CarRms linear_car_rms(const VehicleParams& v, const std::vector<std::vector<Harmonic>>& tracks,
                      const std::vector<int>& track_of, const std::vector<double>& lead) {
  using C = std::complex<double>;
  const VehicleLayout l = v.layout;
  const int n = v.corners(), dof = 3 + n;
  const CarBody& b = v.car.body(l);
  // M, C, K of V1-V4 (k_n = 0): each corner's spring and damper act on
  // d_i = J_i q - x_w,i with J_i = [1, x_i, y_i]; the anti-roll bar on d_i - d_j.
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(dof, dof), damp = mass, stiff = mass;
  mass(0, 0) = b.sprung_mass, mass(1, 1) = b.pitch_inertia;
  mass(2, 2) = l == VehicleLayout::full ? b.roll_inertia : 1.0;  // the half car's phi: a decoupled unit mass at rest
  std::vector<Eigen::VectorXd> stroke_row(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto p = v.car.position(l, i);
    const CornerParams& c = v.car.corner(l, i);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(dof);
    g(0) = 1.0, g(1) = p[0], g(2) = p[1], g(3 + i) = -1.0;
    stroke_row[static_cast<std::size_t>(i)] = g;
    stiff += c.spring_stiffness * g * g.transpose();
    damp += c.damping * g * g.transpose();
    stiff(3 + i, 3 + i) += c.tire_stiffness;
    mass(3 + i, 3 + i) = c.unsprung_mass;
  }
  if (l == VehicleLayout::full)
    for (int i = 0; i < n; i += 2) {
      const double k = CarParams::is_front(l, i) ? b.anti_roll_front : b.anti_roll_rear;
      const Eigen::VectorXd g = stroke_row[static_cast<std::size_t>(i)] - stroke_row[static_cast<std::size_t>(i + 1)];
      stiff += k * g * g.transpose();
    }
  if (l != VehicleLayout::full) stiff(2, 2) = 1.0;

  std::vector<double> s2(static_cast<std::size_t>(n)), t2 = s2, a2 = s2;
  double h2 = 0, p2 = 0, r2 = 0, hw2 = 0, pw2 = 0, rw2 = 0;
  // Harmonic K of every track at once: the tracks share eq (5)'s frequency
  // grid, so an independent realisation differs in its phases only, and the
  // wheels see the sum of the tracks' phasors at each frequency.
  const std::size_t m = tracks.empty() ? 0 : tracks[0].size();
  for (const auto& t : tracks)
    if (t.size() != m) throw ConfigError("linear_car_rms: the tracks must share their harmonics' frequencies");
  for (std::size_t hk = 0; hk < m; ++hk) {
    const double f = tracks[0][hk].frequency;
    const double w = 2.0 * std::numbers::pi * f;
    const Eigen::MatrixXcd a = (-w * w) * mass.cast<C>() + C(0.0, w) * damp.cast<C>() + stiff.cast<C>();
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(dof);
    std::vector<C> road(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const Harmonic& h = tracks[static_cast<std::size_t>(track_of[static_cast<std::size_t>(i)])][hk];
      if (h.frequency != f) throw ConfigError("linear_car_rms: the tracks must share their harmonics' frequencies");
      // A sin(w (t + lead) + phase) as the phasor A e^{j (w lead + phase)}.
      road[static_cast<std::size_t>(i)] = h.amplitude * std::exp(C(0.0, w * lead[static_cast<std::size_t>(i)] + h.phase));
      rhs(3 + i) = v.car.corner(l, i).tire_stiffness * road[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXcd q = a.partialPivLu().solve(rhs);
    const double pw = 0.5;  // the mean square of a unit sinusoid
    h2 += std::norm(-w * w * q(0)) * pw;
    p2 += std::norm(-w * w * q(1)) * pw;
    if (l == VehicleLayout::full) r2 += std::norm(-w * w * q(2)) * pw;
    const double wk = wk_gain(f), we = we_gain(f);
    hw2 += wk * wk * std::norm(-w * w * q(0)) * pw;
    pw2 += we * we * std::norm(-w * w * q(1)) * pw;
    if (l == VehicleLayout::full) rw2 += we * we * std::norm(-w * w * q(2)) * pw;
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const C d = stroke_row[ui].cast<C>().dot(q);
      const C zi = d + q(3 + i);  // the body over the corner
      s2[ui] += std::norm(d) * pw;
      t2[ui] += std::norm(q(3 + i) - road[ui]) * pw;
      a2[ui] += std::norm(-w * w * zi) * pw;
    }
  }
  CarRms r;
  r.heave_acc = std::sqrt(h2), r.pitch_acc = std::sqrt(p2), r.roll_acc = std::sqrt(r2);
  r.heave_acc_wk = std::sqrt(hw2), r.pitch_acc_we = std::sqrt(pw2), r.roll_acc_we = std::sqrt(rw2);
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const VehicleParams q = v.corner_car(i);
    r.stroke.push_back(std::sqrt(s2[ui]));
    r.tire_load_ratio.push_back(q.tire_stiffness / q.static_tire_load() * std::sqrt(t2[ui]));
    r.body_acc.push_back(std::sqrt(a2[ui]));
  }
  return r;
}

}  // namespace raisc
