#pragma once
// HOSM-NSTSM's law (eqs 10-22, hosm_nstsm.hpp) written once as a template
// over the value type: T = double for one run (HosmLaw), T = simd::Vec
// for the closed loop in lanes (one scenario, with its own gains, per lane). The
// fractional powers are exp(g log|z|) with the lanes' exp and log
// (core/simd/lanes.hpp), so both paths give the same bits.
#include "core/simd/lanes.hpp"

namespace raisc {

/// The law's parameters and the design model's constants it reads.
template <class T>
struct HosmCoeffs {
  T kappa1, kappa2, beta1, beta2;  ///< the tuned set (eq 34)
  T beta, theta;                   ///< exponents of eq (20)
  T gamma1, gamma2, inv_gamma3;    ///< eq (10); 1/gamma3 of eq (11)
  T Theta, epsilon, x_d, rate_floor;
  T use_tire_deflection;           ///< 1: f_u from the measured tyre deflection, 0: unknown
  T M;                             ///< (m_b + m_w)/(m_b m_w) [1/kg]
  T ks, kn, cp, kt_over_mw;        ///< design model [N/m, N/m^3, N s/m, 1/s^2]
  T leak, hydM;                    ///< C_tp alpha [1/s], M A_p^2 alpha
  T valve_k, ps, inv_ap;           ///< valve coefficient, P_s [Pa], 1/A_p [1/m^2]
};

/// Every intermediate of the law at one sample, for tests and diagnostics.
template <class T>
struct HosmTermsT {
  T x1, x2, x3, fu;
  T s0, s0d, s0dd;  ///< sigma0, sigma0', sigma0'' as the law estimates it
  T s1, s1d, s2, S;
  T f1, f2, f3, f3_guarded;
  T phi1, phi1_dot, phi2, psi;
  T sig_s2;          ///< sig(sigma2)^(1/gamma3)
  T log_abs_S;       ///< log|S| (-inf at S = 0), shared by eq (20) and its integral
  T u_r, numerator;  ///< bracket of eq (19)
  T lambda_u;        ///< for the sign of U
  T u;               ///< valve opening of eq (19) [m]
};
using HosmTerms = HosmTermsT<double>;

/// The law at stroke x1 [m], stroke rate x2 [m/s], force [N] and tyre
/// deflection [m], with the integrals I1 = int sig(sigma2)^(1/gamma3) and
/// I2 = int sig(S)^theta.
template <class T>
RAISC_KERNEL HosmTermsT<T> hosm_terms(const HosmCoeffs<T>& c, T stroke, T rate, T force, T tire_deflection, T i1, T i2) {
  using namespace simd;
  HosmTermsT<T> t;
  t.x1 = stroke;
  t.x2 = rate;
  t.x3 = c.M * force;
  // f_u = k_t (x_w - x_f) / m_w enters x1'' with a plus sign (eq 14):
  // x1'' = xb'' - xw'' and xw'' contains -k_t (x_w - x_f)/m_w.
  t.fu = select(c.use_tire_deflection != 0.0, c.kt_over_mw * tire_deflection, T{});
  t.phi1 = -c.M * (c.ks * t.x1 + c.kn * t.x1 * t.x1 * t.x1 + c.cp * t.x2);
  t.phi2 = -c.leak * t.x3 - c.hydM * t.x2;

  t.s0 = t.x1 - c.x_d;
  t.s0d = t.x2;
  const T g2 = t.x3 + t.phi1;
  t.s0dd = g2 + t.fu;
  t.phi1_dot = -c.M * (c.ks * t.x2 + 3.0 * c.kn * t.x1 * t.x1 * t.x2 + c.cp * t.s0dd);

  // Fractional powers, each computed once: a0 = |s0'|^(gamma1 - 1),
  // a1 = |s1'|^(gamma2 - 1).
  const T abs0 = max(abs(t.s0d), c.rate_floor);
  const T a0 = exp((c.gamma1 - 1.0) * log(abs0));
  const T sg0 = sign(t.s0d);
  t.s1 = c.beta1 * t.s0 + sg0 * abs0 * a0;
  t.s1d = c.beta1 * t.s0d + c.gamma1 * a0 * t.s0dd;
  const T abs1 = max(abs(t.s1d), c.rate_floor);
  const T a1 = exp((c.gamma2 - 1.0) * log(abs1));
  t.s2 = c.beta2 * t.s1 + sign(t.s1d) * abs1 * a1;
  t.sig_s2 = select(t.s2 == 0.0, T{}, sign(t.s2) * exp(c.inv_gamma3 * log(abs(t.s2))));
  t.S = t.s2 + c.Theta * i1;

  t.f1 = c.beta2 * c.gamma1 * a0 + c.beta1 * c.gamma2 * a1;
  t.f2 = c.gamma1 * (c.gamma1 - 1.0) * c.gamma2 * a1 * (a0 / abs0) * sg0;
  t.f3 = c.gamma1 * c.gamma2 * a1 * a0;
  t.f3_guarded = select(t.f3 >= c.epsilon, t.f3, c.epsilon);

  const T g3 = t.phi2 + t.phi1_dot;
  t.psi = c.beta1 * c.beta2 * t.x2 + t.f1 * t.s0dd + t.f2 * t.s0dd * t.s0dd + t.f3 * g3;

  t.log_abs_S = log(abs(t.S));
  const T sigS_beta = select(t.S == 0.0, T{}, sign(t.S) * exp(c.beta * t.log_abs_S));
  t.u_r = -c.kappa1 * sigS_beta - c.kappa2 * i2;
  t.numerator = -c.Theta * t.sig_s2 - t.psi + t.u_r;
  // lambda_u (eq 35) for the sign of U, which is the sign of the bracket.
  const T su = sign(t.numerator);
  t.lambda_u = c.valve_k * sqrt(abs(c.ps - su * force * c.inv_ap));
  const T denom = t.f3_guarded * c.M * t.lambda_u;
  t.u = select(denom > 0.0, t.numerator / denom, T{});
  return t;
}

/// Forward-Euler step of the two integrals over the sample period dt [s]
/// (the command is held in between).
template <class T>
RAISC_KERNEL void hosm_integrate(const HosmCoeffs<T>& c, const HosmTermsT<T>& t, double dt, T& i1, T& i2) {
  using namespace simd;
  i1 = i1 + dt * t.sig_s2;
  i2 = select(t.S == 0.0, i2, i2 + dt * sign(t.S) * exp(c.theta * t.log_abs_S));
}

}  // namespace raisc
