#pragma once
// HOSM-NSTSM: the paper's recursive non-singular terminal sliding mode
// controller with the modified super-twisting term (Sect 3.2, eqs 10-22),
// written as docs/derivations.md "Controller" derives it.
//
// States (eq 8-9): x1 = x_b - x_w [m], x2 = x1' [m/s], x3 = M F_a [m/s^2],
// M = (m_b + m_w)/(m_b m_w). With sig(z)^g = |z|^g sign(z):
//
//   x1'' = x3 + phi1 + f_u,  phi1 = -M (k_s x1 + k_n x1^3 + c_p x2),
//                            f_u  = k_t (x_w - x_f)/m_w   (road, unknown)
//   x3'  = M lambda_u U + phi2,  phi2 = -C_tp alpha x3 - M A_p^2 alpha x2
//
//   sigma0 = x1 - x_d                                                  (10)
//   sigma1 = beta1 sigma0 + sig(sigma0')^gamma1
//   sigma2 = beta2 sigma1 + sig(sigma1')^gamma2
//   S      = sigma2 + Theta int sig(sigma2)^(1/gamma3) dt               (11)
//   S'     = Theta sig(sigma2)^(1/gamma3) + beta1 beta2 s0' + f1 s0''
//            + f2 s0''^2 + f3 s0'''                                     (12)
//   f1 = beta2 gamma1 |s0'|^(gamma1-1) + beta1 gamma2 |s1'|^(gamma2-1)
//   f2 = gamma1 (gamma1-1) gamma2 |s1'|^(gamma2-1) |s0'|^(gamma1-2) sign(s0')
//   f3 = gamma1 gamma2 |s1'|^(gamma2-1) |s0'|^(gamma1-1)                (13)
//   Psi = beta1 beta2 g1 + f1 g2 + f2 g2^2 + f3 g3,                      (17)
//         g1 = x2, g2 = x3 + phi1, g3 = phi2 + phi1'
//   U   = [-Theta sig(sigma2)^(1/gamma3) - Psi + u_r] / (f3 M lambda_u)  (19)
//   u_r = -kappa1 sig(S)^beta - kappa2 int sig(S)^theta dt             (20)
//   f3 is replaced by epsilon where f3 < epsilon                         (22)
//
// The road term f_u is the unknown disturbance Delta (16): sigma0'' is
// estimated by its known part g2 (paper default). With
// use_tire_deflection the measured tyre deflection gives f_u exactly and
// sigma0'' = g2 + f_u (only f_u' stays unknown).
//
// Units: U [m], S [m/s^(...)]: sigma1 mixes m and (m/s)^gamma1, as in the
// paper; the gains absorb the units.
#include <memory>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/law_controller.hpp"
#include "core/control/gain_range.hpp"
#include "core/control/hosm_law.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

struct HosmParams {
  // Tuned set C = [kappa1 kappa2 beta1 beta2] (eq 34); default: the
  // paper's C_B (Table 2).
  double kappa1 = 440.0;
  double kappa2 = 512.0;
  double beta1 = 39.0;
  double beta2 = 7.8;
  double beta = 0.6;     ///< super-twisting exponent of eq (20), 0.5 <= beta < 1
  double theta = 0.2;    ///< integral exponent of eq (20), 1 - 2 beta + theta = 0
  double gamma1 = 0.33;  ///< eq (10)
  double gamma2 = 1.66;  ///< eq (10)
  double gamma3 = 3.0;   ///< eq (11)
  double Theta = 0.01;   ///< eq (11)
  /// epsilon of eq (22). The paper sets "zeta = 0.8", defined nowhere; we
  /// read it as epsilon (docs/controllers.md).
  double epsilon = 0.8;
  double x_d = 0.0;      ///< stroke reference [m]
  bool use_tire_deflection = false;
  /// |sigma0'| and |sigma1'| are floored here inside the fractional powers
  /// [same units as the rate]. With the paper's gamma1 = 0.33 < 1, f2 and f3
  /// grow without bound as sigma0' -> 0 and the guard of eq (22), which only
  /// bounds f3 from below, cannot stop it; the floor (a rate resolution of
  /// 1 mm/s) is what makes the law's figures independent of the step
  /// (docs/controllers.md).
  double rate_floor = 1e-3;

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {kappa1, kappa2, beta1, beta2}; }
  /// Sets the tuned gains in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { kappa1 = x[0]; kappa2 = x[1]; beta1 = x[2]; beta2 = x[3]; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The law as the loop runs it (law_controller.hpp): eqs (19)-(20) at the
/// sample, then the integrals I1 = int sig(sigma2)^(1/gamma3) and I2 = int
/// sig(S)^theta advanced by forward Euler over the period dt [s].
struct HosmLaw {
  template <class T>
  using Coeffs = HosmCoeffs<T>;
  template <class T>
  struct State {
    T i1{}, i2{};
  };
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>& in, double dt, State<T>& s) {
    const HosmTermsT<T> t = hosm_terms(c, in.stroke, in.stroke_rate, in.force, in.tire_deflection, s.i1, s.i2);
    hosm_integrate(c, t, dt, s.i1, s.i2);
    return t.u;
  }
};

/// The law's constants for parameters p on the design model (what the
/// controller believes the plant is). Throws ConfigError for invalid p.
HosmCoeffs<double> hosm_coeffs(const HosmParams& p, const VehicleParams& v, const ActuatorParams& a);

/// The law at measurement input `in` with integrals i1, i2 (tests, diagnostics).
inline HosmTerms hosm_terms(const HosmCoeffs<double>& c, const LawInput<double>& in, double i1, double i2) {
  return hosm_terms(c, in.stroke, in.stroke_rate, in.force, in.tire_deflection, i1, i2);
}

/// The design `hosm`. Throws ConfigError for invalid p.
std::unique_ptr<Controller> make_hosm_controller(const HosmParams& p, const VehicleParams& v, const ActuatorParams& a);

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::HosmLaw);
