#pragma once
// Nonlinear quarter car with a four-way-valve hydraulic actuator
// (paper eqs 1, 2, 6, 7; docs/derivations.md "Plant").
//
//   m_b xb_ddot = -F_s - c_p (xb_dot - xw_dot) + F_a                    (1)
//   m_w xw_ddot =  F_s - k_t (x_w - x_f) + c_p (xb_dot - xw_dot) - F_a  (1)
//   F_s = k_s (x_b - x_w) + k_n (x_b - x_w)^3                           (2)
//   dF_a/dt = lambda_1 U - C_tp alpha F_a - A_p^2 alpha (xb_dot - xw_dot) (6-7)
//   lambda_1 = A_p C_d w alpha / sqrt(rho) sign(dp) sqrt(|dp|),
//   dp = P_s - sign(U) F_a / A_p                      (35, flow sign kept)
//
// Units: m, m/s, N, s. Positive up; stroke = x_b - x_w. x_f is the road
// elevation under the tyre. With the actuator absent ("passive", Table 4)
// F_a is identically zero and the plant is the spring and damper alone.
#include <cmath>

#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

/// Plant state (the paper's x = [x_b - x_w, ...] is derived from it).
struct PlantState {
  double xb = 0.0;  ///< sprung mass displacement [m]
  double vb = 0.0;  ///< sprung mass velocity [m/s]
  double xw = 0.0;  ///< unsprung mass displacement [m]
  double vw = 0.0;  ///< unsprung mass velocity [m/s]
  double fa = 0.0;  ///< actuator force [N]

  double stroke() const { return xb - xw; }
  double stroke_rate() const { return vb - vw; }
  bool finite() const { return std::isfinite(xb + vb + xw + vw + fa); }
};

class QuarterCar {
 public:
  /// Throws ConfigError when either parameter set is invalid. Whether the
  /// actuator is present is chosen per call (derivative<kActuator>).
  QuarterCar(const VehicleParams& vehicle, const ActuatorParams& actuator);

  const VehicleParams& vehicle() const { return v_; }
  const ActuatorParams& actuator() const { return a_; }

  /// Suspension force on the sprung mass excluding the actuator:
  /// -F_s - c_p (xb_dot - xw_dot) [N].
  double passive_force(const PlantState& s) const {
    const double d = s.xb - s.xw;
    return -(ks_ * d + kn_ * d * d * d) - cp_ * (s.vb - s.vw);
  }
  /// Sprung mass acceleration xb_ddot [m/s^2], eq (1).
  double body_acc(const PlantState& s) const { return (passive_force(s) + s.fa) * inv_mb_; }
  /// Unsprung mass acceleration xw_ddot [m/s^2], eq (1).
  double wheel_acc(const PlantState& s, double xf) const {
    return (-passive_force(s) - s.fa - kt_ * (s.xw - xf)) * inv_mw_;
  }
  /// S_c = k_t |x_w - x_f| / ((m_b + m_w) g), end of Sect 2 [-].
  double tire_load_ratio(const PlantState& s, double xf) const {
    return std::abs(s.xw - xf) * kt_over_fst_;
  }
  /// lambda_1 of eq (35) in force form [N/(s m)]; U's sign picks the port.
  /// The pressure drop across the metering edge is dp = P_s - sign(U) F_a/A_p;
  /// eq (35) writes sqrt(|dp|), which would let the valve push the load
  /// pressure past the supply pressure. The plant keeps the sign of dp
  /// (Merritt: the flow reverses when |P_L| > P_s), sign(dp) sqrt(|dp|).
  /// Controllers, which believe eq (35), use the paper's sqrt(|dp|).
  double lambda1(double fa, double u) const {
    const double sgn = (u > 0.0) - (u < 0.0);
    return valve_k_ * signed_sqrt(ps_ - sgn * fa * inv_ap_);
  }
  static double signed_sqrt(double x) { return x >= 0.0 ? std::sqrt(x) : -std::sqrt(-x); }

  /// Time derivative of the state for road elevation xf and valve opening u.
  template <bool kActuator>
  PlantState derivative(const PlantState& s, double xf, double u) const {
    const double d = s.xb - s.xw;
    const double dv = s.vb - s.vw;
    const double fs = ks_ * d + kn_ * d * d * d + cp_ * dv;  // spring + damper
    const double fa = kActuator ? s.fa : 0.0;
    PlantState r;
    r.xb = s.vb;
    r.vb = (fa - fs) * inv_mb_;
    r.xw = s.vw;
    r.vw = (fs - fa - kt_ * (s.xw - xf)) * inv_mw_;
    if constexpr (kActuator) {
      const double sgn = (u > 0.0) - (u < 0.0);
      r.fa = valve_k_ * signed_sqrt(ps_ - sgn * s.fa * inv_ap_) * u -
             leak_ * s.fa - hyd_k_ * dv;
    } else {
      r.fa = 0.0;
    }
    return r;
  }

  /// One classical RK4 step of length h with u held (zero-order hold);
  /// xf0, xfm, xf1 are the road at t, t + h/2, t + h.
  template <bool kActuator>
  void rk4_step(PlantState& s, double xf0, double xfm, double xf1, double u, double h) const {
    const PlantState k1 = derivative<kActuator>(s, xf0, u);
    const PlantState k2 = derivative<kActuator>(axpy(s, 0.5 * h, k1), xfm, u);
    const PlantState k3 = derivative<kActuator>(axpy(s, 0.5 * h, k2), xfm, u);
    const PlantState k4 = derivative<kActuator>(axpy(s, h, k3), xf1, u);
    const double w = h / 6.0;
    s.xb += w * (k1.xb + 2.0 * (k2.xb + k3.xb) + k4.xb);
    s.vb += w * (k1.vb + 2.0 * (k2.vb + k3.vb) + k4.vb);
    s.xw += w * (k1.xw + 2.0 * (k2.xw + k3.xw) + k4.xw);
    s.vw += w * (k1.vw + 2.0 * (k2.vw + k3.vw) + k4.vw);
    s.fa += w * (k1.fa + 2.0 * (k2.fa + k3.fa) + k4.fa);
  }

 private:
  static PlantState axpy(const PlantState& s, double a, const PlantState& k) {
    return {s.xb + a * k.xb, s.vb + a * k.vb, s.xw + a * k.xw, s.vw + a * k.vw, s.fa + a * k.fa};
  }

  VehicleParams v_;
  ActuatorParams a_;
  double ks_, kn_, cp_, kt_, inv_mb_, inv_mw_, kt_over_fst_;
  double valve_k_, ps_, inv_ap_, leak_, hyd_k_;
};

}  // namespace raisc
