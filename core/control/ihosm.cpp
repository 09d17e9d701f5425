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

IhosmController::IhosmController(const IhosmParams& p, const VehicleParams& v, const ActuatorParams& a) : p_(p) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  mb_ = v.sprung_mass;
  ks_ = v.spring_stiffness;
  kn_ = v.spring_cubic;
  cp_ = v.damping;
  leak_ = a.leakage * a.alpha;
  hyd_k_ = a.piston_area * a.piston_area * a.alpha;
  valve_k_ = a.valve_coefficient();
  ps_ = a.supply_pressure;
  inv_ap_ = 1.0 / a.piston_area;
}

double IhosmController::command(const Measurement& m, double dt, ControllerState& s) const {
  // State: v[0] = q = int xb', v[1] = int z, v[2] = int sign(sigma).
  const IhosmParams& p = p_;
  const double x1 = m.stroke, x2 = m.stroke_rate, vb = m.body_vel, fa = m.force;
  const double q = s.v[0];
  const double fs = ks_ * x1 + kn_ * x1 * x1 * x1;
  const double ab = (fa - fs - cp_ * x2) / mb_;  // body acceleration on the model
  const double s1 = vb + p.c1 * q;
  const double fd_raw = fs - mb_ * (p.c1 * vb + p.k1 * s1) - p.k_x * x1;
  const double fd = std::clamp(fd_raw, -p.force_limit, p.force_limit);
  // F_d' on the model: s1' = ab + c1 xb', F_s' = (k_s + 3 k_n x1^2) x1'.
  const double fd_dot = std::abs(fd_raw) < p.force_limit
                            ? (ks_ + 3.0 * kn_ * x1 * x1) * x2 - mb_ * ((p.c1 + p.k1) * ab + p.k1 * p.c1 * vb) - p.k_x * x2
                            : 0.0;
  const double z = fa - fd;
  const double sigma = z + p.k2 * s.v[1];
  const double sg = (sigma > 0.0) - (sigma < 0.0);
  const double k3 = 1.5 * std::sqrt(p.L), k4 = 1.1 * p.L;
  const double n = leak_ * fa + hyd_k_ * x2 + fd_dot - p.k2 * z - k3 * std::sqrt(std::abs(sigma)) * sg - k4 * s.v[2];
  const double su = (n > 0.0) - (n < 0.0);
  const double lam = valve_k_ * std::sqrt(std::max(std::abs(ps_ - su * fa * inv_ap_), 1e-3 * ps_));
  s.v[0] += dt * vb;
  s.v[1] += dt * z;
  s.v[2] += dt * sg;
  return n / lam;
}

}  // namespace raisc
