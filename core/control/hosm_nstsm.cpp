#include "core/control/hosm_nstsm.hpp"

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

namespace {
inline double sgn(double z) { return (z > 0.0) - (z < 0.0); }
}  // namespace

const std::vector<GainRange>& HosmParams::gain_ranges() {
  static const std::vector<GainRange> r = {
      {"kappa1", 0.0, 1000.0, "Table 2 range of kappa1"},
      {"kappa2", 0.0, 1000.0, "Table 2 range of kappa2"},
      {"beta1", 0.0, 50.0, "Table 2 range of beta1"},
      {"beta2", 0.0, 50.0, "Table 2 range of beta2"},
  };
  return r;
}

void HosmParams::describe(FieldRegistry& r, const std::string& p) {
  r.number(p + "kappa1", kappa1, "-", "kappa1 of u_r (eq 20), tuned, range [0, 1000]");
  r.number(p + "kappa2", kappa2, "-", "kappa2 of u_r (eq 20), tuned, range [0, 1000]");
  r.number(p + "beta1", beta1, "1/s", "beta1 of sigma1 (eq 10), tuned, range [0, 50]");
  r.number(p + "beta2", beta2, "1/s", "beta2 of sigma2 (eq 10), tuned, range [0, 50]");
  r.number(p + "beta", beta, "-", "super-twisting exponent of eq (20), 0.5 <= beta < 1");
  r.number(p + "theta", theta, "-", "integral exponent of eq (20), 1 - 2 beta + theta = 0");
  r.number(p + "gamma1", gamma1, "-", "gamma1 of eq (10)");
  r.number(p + "gamma2", gamma2, "-", "gamma2 of eq (10)");
  r.number(p + "gamma3", gamma3, "-", "gamma3 of eq (11)");
  r.number(p + "Theta", Theta, "-", "Theta of eq (11)");
  r.number(p + "epsilon", epsilon, "-", "epsilon guard on f3 (eq 22; the paper's zeta = 0.8)");
  r.number(p + "x_d", x_d, "m", "stroke reference x_d");
  r.flag(p + "use_tire_deflection", use_tire_deflection,
         "use the measured tyre deflection for f_u (default false: f_u is the unknown disturbance)");
  r.number(p + "rate_floor", rate_floor, "-", "floor of |sigma0'|, |sigma1'| inside negative powers");
}

std::string HosmParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  if (!(beta >= 0.5 && beta < 1.0))
    return "controller.beta = " + rules::fmt(beta) + ": must satisfy 0.5 <= beta < 1 (Theorem 1)";
  if (!(std::abs(1.0 - 2.0 * beta + theta) <= 1e-9))
    return "controller.theta = " + rules::fmt(theta) + ": must satisfy 1 - 2 beta + theta = 0 (eq 20), i.e. theta = " +
           rules::fmt(2.0 * beta - 1.0);
  for (auto e : {rules::positive("controller.gamma1", gamma1), rules::positive("controller.gamma2", gamma2),
                 rules::positive("controller.gamma3", gamma3), rules::non_negative("controller.Theta", Theta),
                 rules::positive("controller.epsilon", epsilon), rules::positive("controller.rate_floor", rate_floor)})
    if (!e.empty()) return e;
  if (!std::isfinite(x_d)) return "controller.x_d: must be finite";
  return {};
}

HosmNstsmController::HosmNstsmController(const HosmParams& p, const VehicleParams& v, const ActuatorParams& a)
    : p_(p) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  M_ = (v.sprung_mass + v.unsprung_mass) / (v.sprung_mass * v.unsprung_mass);
  ks_ = v.spring_stiffness;
  kn_ = v.spring_cubic;
  cp_ = v.damping;
  kt_over_mw_ = v.tire_stiffness / v.unsprung_mass;
  leak_ = a.leakage * a.alpha;
  hydM_ = M_ * a.piston_area * a.piston_area * a.alpha;
  valve_k_ = a.valve_coefficient();
  ps_ = a.supply_pressure;
  inv_ap_ = 1.0 / a.piston_area;
}

HosmTerms HosmNstsmController::terms(const Measurement& m, double i1, double i2) const {
  const HosmParams& p = p_;
  HosmTerms t;
  t.x1 = m.stroke;
  t.x2 = m.stroke_rate;
  t.x3 = M_ * m.force;
  // f_u = k_t (x_w - x_f) / m_w enters x1'' with a plus sign (eq 14):
  // x1'' = xb'' - xw'' and xw'' contains -k_t (x_w - x_f)/m_w.
  t.fu = p.use_tire_deflection ? kt_over_mw_ * m.tire_deflection : 0.0;
  t.phi1 = -M_ * (ks_ * t.x1 + kn_ * t.x1 * t.x1 * t.x1 + cp_ * t.x2);
  t.phi2 = -leak_ * t.x3 - hydM_ * t.x2;

  t.s0 = t.x1 - p.x_d;
  t.s0d = t.x2;
  const double g2 = t.x3 + t.phi1;
  t.s0dd = g2 + t.fu;
  t.phi1_dot = -M_ * (ks_ * t.x2 + 3.0 * kn_ * t.x1 * t.x1 * t.x2 + cp_ * t.s0dd);

  // Fractional powers, each computed once: a0 = |s0'|^(gamma1 - 1),
  // a1 = |s1'|^(gamma2 - 1).
  const double abs0 = std::max(std::abs(t.s0d), p.rate_floor);
  const double a0 = std::exp((p.gamma1 - 1.0) * std::log(abs0));
  const double sg0 = sgn(t.s0d);
  t.s1 = p.beta1 * t.s0 + sg0 * abs0 * a0;
  t.s1d = p.beta1 * t.s0d + p.gamma1 * a0 * t.s0dd;
  const double abs1 = std::max(std::abs(t.s1d), p.rate_floor);
  const double a1 = std::exp((p.gamma2 - 1.0) * std::log(abs1));
  t.s2 = p.beta2 * t.s1 + sgn(t.s1d) * abs1 * a1;
  t.sig_s2 = t.s2 == 0.0 ? 0.0 : sgn(t.s2) * std::pow(std::abs(t.s2), 1.0 / p.gamma3);
  t.S = t.s2 + p.Theta * i1;

  t.f1 = p.beta2 * p.gamma1 * a0 + p.beta1 * p.gamma2 * a1;
  t.f2 = p.gamma1 * (p.gamma1 - 1.0) * p.gamma2 * a1 * (a0 / abs0) * sg0;
  t.f3 = p.gamma1 * p.gamma2 * a1 * a0;
  t.f3_guarded = t.f3 >= p.epsilon ? t.f3 : p.epsilon;

  const double g3 = t.phi2 + t.phi1_dot;
  t.psi = p.beta1 * p.beta2 * t.x2 + t.f1 * t.s0dd + t.f2 * t.s0dd * t.s0dd + t.f3 * g3;

  double sigS_beta = 0.0;
  if (t.S != 0.0) sigS_beta = sgn(t.S) * std::exp(p.beta * std::log(std::abs(t.S)));
  t.u_r = -p.kappa1 * sigS_beta - p.kappa2 * i2;
  t.numerator = -p.Theta * t.sig_s2 - t.psi + t.u_r;
  // lambda_u (eq 35) for the sign of U, which is the sign of the bracket.
  const double su = sgn(t.numerator);
  t.lambda_u = valve_k_ * std::sqrt(std::abs(ps_ - su * m.force * inv_ap_));
  const double denom = t.f3_guarded * M_ * t.lambda_u;
  t.u = denom > 0.0 ? t.numerator / denom : 0.0;
  return t;
}

double HosmNstsmController::command(const Measurement& m, double dt, ControllerState& s) const {
  const HosmTerms t = terms(m, s.v[0], s.v[1]);
  // Forward-Euler integrals over the sample period (held command).
  s.v[0] += dt * t.sig_s2;
  if (t.S != 0.0) s.v[1] += dt * (t.S > 0.0 ? 1.0 : -1.0) * std::exp(p_.theta * std::log(std::abs(t.S)));
  return t.u;
}

}  // namespace raisc
