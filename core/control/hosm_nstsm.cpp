#include "core/control/hosm_nstsm.hpp"

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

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

HosmCoeffs<double> hosm_coeffs(const HosmParams& p, const VehicleParams& v, const ActuatorParams& a) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  const double M = (v.sprung_mass + v.unsprung_mass) / (v.sprung_mass * v.unsprung_mass);
  return HosmCoeffs<double>{p.kappa1, p.kappa2, p.beta1, p.beta2, p.beta, p.theta, p.gamma1, p.gamma2,
                            1.0 / p.gamma3, p.Theta, p.epsilon, p.x_d, p.rate_floor,
                            p.use_tire_deflection ? 1.0 : 0.0, M, v.spring_stiffness, v.spring_cubic, v.damping,
                            v.tire_stiffness / v.unsprung_mass, a.leakage * a.alpha,
                            M * a.piston_area * a.piston_area * a.alpha, a.valve_coefficient(), a.supply_pressure,
                            1.0 / a.piston_area};
}

std::unique_ptr<Controller> make_hosm_controller(const HosmParams& p, const VehicleParams& v, const ActuatorParams& a) {
  return std::make_unique<LawController<HosmLaw>>("hosm", hosm_coeffs(p, v, a));
}

}  // namespace raisc
