#pragma once
// LQR / H2-optimal full-state feedback on the linearised quarter car with an
// ideal force actuator: the reference for what linear optimal control can
// do with the same force budget.
//
// State z = [x_b - x_w, xb', x_w - x_f, xw'], input F, road velocity xf' as
// the disturbance (white for ISO 8608 with W = 2, so the LQR gain is also
// the H2-optimal state feedback for this cost):
//
//   J = E[ xb''^2 + w_stroke (x1/0.08)^2 + w_tire (k_t (x_w - x_f)/F_st)^2
//          + w_force (F/1500)^2 ]
//
// with xb'' = (-k_s x1 - c_p (xb' - xw') + F)/m_b, so J has a cross term.
// The CARE is solved through the stable invariant subspace of the
// Hamiltonian. F_d = -K z is realised by the inner force loop.
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "core/config/field_registry.hpp"
#include "core/control/state_feedback.hpp"
#include "core/control/gain_range.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/road/harmonic_road.hpp"

namespace raisc {

struct LqrParams : ForceLoopParams {
  double w_stroke = 0.0;  ///< weight on (stroke / 0.08 m)^2, tuned [0, 1000]
  double w_tire = 5.0;    ///< weight on S_c^2, tuned [0, 1000]
  double w_force = 0.1;   ///< weight on (F / 1500 N)^2, tuned [1e-3, 1000]

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {w_stroke, w_tire, w_force}; }
  /// Sets the tuned gains in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { w_stroke = x[0]; w_tire = x[1]; w_force = x[2]; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The LQ problem of the weights on the linearised car (k_n = 0) and its
/// solution: J = E[z'Qz + 2 z'N F + R F^2], P the stabilising solution of
/// the CARE, K = R^-1 (B'P + N'), Ac = A - B K.
struct LqrSolution {
  Eigen::Matrix4d Q, P, Ac;
  Eigen::Vector4d N, K;
  double R = 0.0;
};
/// Throws ConfigError when the Riccati equation has no stabilising solution.
LqrSolution lqr_solution(const VehicleParams& v, const LqrParams& p);

/// K of F = -K z for the linearised car (k_n = 0) and the weights; throws
/// ConfigError when the Riccati equation has no stabilising solution.
std::array<double, 4> lqr_gain(const VehicleParams& v, const LqrParams& p);

/// The stationary covariance X of x' = Acl x + w, w white of intensity W:
/// Acl X + X Acl' + W = 0 (Acl stable).
Eigen::Matrix4d lyapunov(const Eigen::Matrix4d& Acl, const Eigen::Matrix4d& W);

/// The linearised quarter car in the state z above (eq 1-2, k_n = 0):
/// z' = A z + B F + G xf', body acceleration xb'' = Ca z + Da F.
struct LinearQuarterCar {
  Eigen::Matrix4d A;
  Eigen::Vector4d B, G, Ca;
  double Da = 0.0;
  double tire_load_per_deflection = 0.0;  ///< k_t / F_st [1/m]: S_c = this * (x_w - x_f)
};
LinearQuarterCar linear_quarter_car(const VehicleParams& v);

/// Stationary RMS responses of z' = (A - B K) z + G xf' with an ideal force
/// actuator F = -K z exactly (no force loop, no valve, no saturation) and
/// xf' white of two-sided intensity phi [m^2/s] (iso8608_velocity_intensity):
/// the covariance P solves (A - BK) P + P (A - BK)' + phi G G' = 0.
struct H2Response {
  double rms_body_acc = 0.0;         ///< [m/s^2]
  double rms_stroke = 0.0;           ///< [m]
  double rms_tire_load_ratio = 0.0;  ///< RMS S_c [-]
  double rms_force = 0.0;            ///< [N]
};
/// Throws ConfigError when A - B K is not stable (no stationary response).
H2Response h2_response(const VehicleParams& v, const std::array<double, 4>& k, double phi);

/// The stationary variances of the four outputs on harmonics: each output
/// per unit road height at w_K (complex), its variance sum |H|^2 A_K^2 / 2.
struct HarmonicVariances {
  double acc = 0.0, stroke = 0.0, tire_deflection = 0.0, force = 0.0;
  void add(const Harmonic& h, std::complex<double> acc_per_m, std::complex<double> stroke_per_m,
           std::complex<double> tire_deflection_per_m, std::complex<double> force_per_m);
  /// The RMS responses (S_c = tire_load_per_deflection x the tyre deflection).
  H2Response rms(double tire_load_per_deflection) const;
};

/// The same responses on the road the simulator drives (eq 5: harmonics of
/// frequency f_K and amplitude A_K, core/road/harmonic_road.hpp): each
/// output is y = sum_K |H_y(j w_K)| A_K sin(w_K t + ...), so its stationary
/// variance is sum_K |H_y(j w_K)|^2 A_K^2 / 2 whatever the phases, with
/// H_y(jw) = c_y (jw I - (A - B K))^-1 G jw (the road enters as xf' = jw X_f).
/// Throws ConfigError when A - B K is not stable.
H2Response harmonic_response(const VehicleParams& v, const std::array<double, 4>& k, const std::vector<Harmonic>& road);

/// The design `lqr`: StateFeedbackLaw with k = lqr_gain(v, p) through the
/// force loop. Throws ConfigError for invalid p or weights with no
/// stabilising Riccati solution.
std::unique_ptr<Controller> make_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a);

}  // namespace raisc
