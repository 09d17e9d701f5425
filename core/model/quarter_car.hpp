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
#include <type_traits>

#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// Plant state (the paper's x = [x_b - x_w, ...] is derived from it). T is
/// double, or simd::Vec for one scenario per lane (core/simd/lanes.hpp).
template <class T>
struct PlantStateT {
  T xb{};  ///< sprung mass displacement [m]
  T vb{};  ///< sprung mass velocity [m/s]
  T xw{};  ///< unsprung mass displacement [m]
  T vw{};  ///< unsprung mass velocity [m/s]
  T fa{};  ///< actuator force [N]

  T stroke() const { return xb - xw; }
  T stroke_rate() const { return vb - vw; }
  bool finite() const
    requires std::is_same_v<T, double>
  {
    return std::isfinite(xb + vb + xw + vw + fa);
  }
};
using PlantState = PlantStateT<double>;

/// The plant's coefficients, per lane when T is simd::Vec (each scenario
/// its own car: the sprung-mass scatter of robust tuning).
template <class T>
struct PlantCoeffs {
  T ks, kn, cp, kt;        ///< k_s [N/m], k_n [N/m^3], c_p [N s/m], k_t [N/m]
  T inv_mb, inv_mw;        ///< 1/m_b, 1/m_w [1/kg]
  T kt_over_fst;           ///< k_t / ((m_b + m_w) g) [1/m]
  T valve_k, ps, inv_ap;   ///< A_p C_d w alpha / sqrt(rho), P_s [Pa], 1/A_p [1/m^2]
  T leak, hyd_k;           ///< C_tp alpha [1/s], A_p^2 alpha [N s/m^2 ... N/m per m/s]
};

/// lambda_1 of eq (35) in force form [N/(s m)] at force fa [N] and valve
/// opening u [m]: valve_k sign(dp) sqrt(|dp|), dp = P_s - sign(U) F_a / A_p
/// (U's sign picks the port). Eq (35) writes sqrt(|dp|), which would let the
/// valve push the load pressure past the supply pressure; the plant keeps
/// the sign of dp (Merritt: the flow reverses when |P_L| > P_s). Controllers,
/// which believe eq (35), use the paper's form (model_lambda1, force_loop.hpp).
/// The one home of the plant's valve law (valve_lambda1): plant_derivative,
/// QuarterCar::lambda1, the Kalman filters in lanes and each corner of a
/// half or full car (car_model.hpp) call it.
template <class T>
RAISC_KERNEL T valve_lambda1(T valve_k, T ps, T inv_ap, T fa, T u) {
  const T dp = ps - simd::sign(u) * fa * inv_ap;
  const T root = simd::sqrt(simd::abs(dp));
  return valve_k * simd::select(dp >= 0.0, root, -root);
}
template <class T>
RAISC_KERNEL T plant_lambda1(const PlantCoeffs<T>& c, T fa, T u) {
  return valve_lambda1(c.valve_k, c.ps, c.inv_ap, fa, u);
}

/// Time derivative of the state (eqs 1, 2, 6, 7, 35 with the flow's sign
/// kept) for road elevation xf [m] and valve opening u [m]. The one home of
/// the plant's equations: QuarterCar and the closed loop in lanes both call it.
template <bool kActuator, class T>
RAISC_KERNEL PlantStateT<T> plant_derivative(const PlantCoeffs<T>& c, const PlantStateT<T>& s, T xf, T u) {
  const T d = s.xb - s.xw;
  const T dv = s.vb - s.vw;
  const T fs = c.ks * d + c.kn * d * d * d + c.cp * dv;  // spring + damper
  PlantStateT<T> r;
  r.xb = s.vb;
  if constexpr (kActuator) {
    r.vb = (s.fa - fs) * c.inv_mb;
  } else {
    r.vb = (0.0 - fs) * c.inv_mb;
  }
  r.xw = s.vw;
  if constexpr (kActuator) {
    r.vw = (fs - s.fa - c.kt * (s.xw - xf)) * c.inv_mw;
    r.fa = plant_lambda1(c, s.fa, u) * u - c.leak * s.fa - c.hyd_k * dv;
  } else {
    r.vw = (fs - 0.0 - c.kt * (s.xw - xf)) * c.inv_mw;
    r.fa = T{};
  }
  return r;
}

/// -F_s - c_p (xb_dot - xw_dot) [N]: the suspension force on the sprung
/// mass without the actuator.
template <class T>
RAISC_KERNEL T plant_passive_force(const PlantCoeffs<T>& c, const PlantStateT<T>& s) {
  const T d = s.xb - s.xw;
  return -(c.ks * d + c.kn * d * d * d) - c.cp * (s.vb - s.vw);
}
/// xb_ddot [m/s^2], eq (1).
template <class T>
RAISC_KERNEL T plant_body_acc(const PlantCoeffs<T>& c, const PlantStateT<T>& s) {
  return (plant_passive_force(c, s) + s.fa) * c.inv_mb;
}
/// xw_ddot [m/s^2] over road elevation xf [m], eq (1).
template <class T>
RAISC_KERNEL T plant_wheel_acc(const PlantCoeffs<T>& c, const PlantStateT<T>& s, T xf) {
  return (-plant_passive_force(c, s) - s.fa - c.kt * (s.xw - xf)) * c.inv_mw;
}
/// S_c = k_t |x_w - x_f| / ((m_b + m_w) g) [-].
template <class T>
RAISC_KERNEL T plant_tire_load_ratio(const PlantCoeffs<T>& c, const PlantStateT<T>& s, T xf) {
  return simd::abs(s.xw - xf) * c.kt_over_fst;
}

/// One classical RK4 step of length h with u held (zero-order hold);
/// xf0, xfm, xf1 are the road at t, t + h/2, t + h.
template <bool kActuator, class T>
RAISC_KERNEL void plant_rk4_step(const PlantCoeffs<T>& c, PlantStateT<T>& s, T xf0, T xfm, T xf1, T u, double h) {
  auto axpy = [](const PlantStateT<T>& x, double a, const PlantStateT<T>& k) {
    return PlantStateT<T>{x.xb + a * k.xb, x.vb + a * k.vb, x.xw + a * k.xw, x.vw + a * k.vw, x.fa + a * k.fa};
  };
  const PlantStateT<T> k1 = plant_derivative<kActuator>(c, s, xf0, u);
  const PlantStateT<T> k2 = plant_derivative<kActuator>(c, axpy(s, 0.5 * h, k1), xfm, u);
  const PlantStateT<T> k3 = plant_derivative<kActuator>(c, axpy(s, 0.5 * h, k2), xfm, u);
  const PlantStateT<T> k4 = plant_derivative<kActuator>(c, axpy(s, h, k3), xf1, u);
  const double w = h / 6.0;
  s.xb += w * (k1.xb + 2.0 * (k2.xb + k3.xb) + k4.xb);
  s.vb += w * (k1.vb + 2.0 * (k2.vb + k3.vb) + k4.vb);
  s.xw += w * (k1.xw + 2.0 * (k2.xw + k3.xw) + k4.xw);
  s.vw += w * (k1.vw + 2.0 * (k2.vw + k3.vw) + k4.vw);
  s.fa += w * (k1.fa + 2.0 * (k2.fa + k3.fa) + k4.fa);
}

class QuarterCar {
 public:
  /// Throws ConfigError when either parameter set is invalid. Whether the
  /// actuator is present is chosen per call (derivative<kActuator>).
  QuarterCar(const VehicleParams& vehicle, const ActuatorParams& actuator);

  const VehicleParams& vehicle() const { return v_; }
  const ActuatorParams& actuator() const { return a_; }

  /// Suspension force on the sprung mass excluding the actuator:
  /// -F_s - c_p (xb_dot - xw_dot) [N].
  /// Sprung mass acceleration xb_ddot [m/s^2], eq (1).
  double body_acc(const PlantState& s) const { return plant_body_acc(c_, s); }
  /// Unsprung mass acceleration xw_ddot [m/s^2], eq (1).
  double wheel_acc(const PlantState& s, double xf) const { return plant_wheel_acc(c_, s, xf); }
  /// S_c = k_t |x_w - x_f| / ((m_b + m_w) g), end of Sect 2 [-].
  double tire_load_ratio(const PlantState& s, double xf) const { return plant_tire_load_ratio(c_, s, xf); }
  /// lambda_1 of eq (35) with the flow's sign kept (plant_lambda1) [N/(s m)].
  double lambda1(double fa, double u) const { return plant_lambda1(c_, fa, u); }

  /// Time derivative of the state for road elevation xf and valve opening u.
  template <bool kActuator>
  PlantState derivative(const PlantState& s, double xf, double u) const {
    return plant_derivative<kActuator>(c_, s, xf, u);
  }

  /// One classical RK4 step of length h with u held (zero-order hold);
  /// xf0, xfm, xf1 are the road at t, t + h/2, t + h.
  template <bool kActuator>
  void rk4_step(PlantState& s, double xf0, double xfm, double xf1, double u, double h) const {
    plant_rk4_step<kActuator>(c_, s, xf0, xfm, xf1, u, h);
  }

  const PlantCoeffs<double>& coeffs() const { return c_; }

 private:
  VehicleParams v_;
  ActuatorParams a_;
  PlantCoeffs<double> c_;
};

}  // namespace raisc
