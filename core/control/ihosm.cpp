#include "core/control/ihosm.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

const std::vector<GainRange>& IhosmParams::gain_ranges() {
  static const std::vector<GainRange> r = {{"k1", 0.0, 50.0, "I-HOSM body loop gain range"},
                                           {"c1", 0.0, 50.0, "I-HOSM integral weight range"},
                                           {"k_x", 0.0, 50000.0, "I-HOSM stroke spring range"},
                                           {"L", 0.0, 1e6, "I-HOSM super-twisting bound range"}};
  return r;
}

void IhosmParams::describe(FieldRegistry& r, const std::string& p) {
  r.number(p + "k1", k1, "1/s", "body loop gain (tuned, [0, 50])");
  r.number(p + "c1", c1, "1/s", "integral weight of s1 = xb' + c1 int xb' (tuned, [0, 50])");
  r.number(p + "k_x", k_x, "N/m", "stroke centring spring (tuned, [0, 50000])");
  r.number(p + "L", L, "-", "super-twisting Lipschitz bound, k3 = 1.5 sqrt(L), k4 = 1.1 L (tuned, [0, 1e6])");
  r.number(p + "k2", k2, "1/s", "integral sliding weight of the force loop");
  r.number(p + "force_limit", force_limit, "N", "limit on the desired force");
}

std::string IhosmParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  for (auto e : {rules::positive("controller.k2", k2), rules::positive("controller.force_limit", force_limit)})
    if (!e.empty()) return e;
  return {};
}

IhosmCoeffs<double> ihosm_coeffs(const IhosmParams& p, const VehicleParams& v, const ActuatorParams& a) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  return {p.k1,
          p.c1,
          p.k_x,
          1.5 * std::sqrt(p.L),
          1.1 * p.L,
          p.k2,
          p.force_limit,
          v.sprung_mass,
          v.spring_stiffness,
          v.spring_cubic,
          v.damping,
          a.leakage * a.alpha,
          a.piston_area * a.piston_area * a.alpha,
          a.valve_coefficient(),
          a.supply_pressure,
          1.0 / a.piston_area};
}

std::unique_ptr<Controller> make_ihosm_controller(const IhosmParams& p, const VehicleParams& v, const ActuatorParams& a) {
  return std::make_unique<LawController<IhosmLaw>>("ihosm", ihosm_coeffs(p, v, a));
}

}  // namespace raisc
