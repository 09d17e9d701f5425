#pragma once
// The actuator's force dynamics alone (eq 6-7 read as force dynamics, the
// plant's signed valve flow), integrated over a bench record: the fit's
// model, templated on the scalar so that Ceres' Jets flow through it.
//
//   dF/dt = A_p (C_d w) alpha / sqrt(rho) s(dp) U - C_tp alpha F - A_p^2 alpha v   [N/s]
//   dp = P_s - sign(U) F / A_p                                                     [Pa]
//
// with U the valve opening [m] and v = xb' - xw' [m/s] the piston velocity.
//
// s is the signed square root sgn(dp) sqrt(|dp|) smoothed over a width delta
// [Pa]: s(x) = x (x^2 + delta^2)^(-1/4). It equals sgn(x) sqrt|x| to a
// relative 1 - (1 + delta^2/x^2)^(-1/4) <= delta^2 / (4 x^2) (2.5e-5 at
// |x| = 100 delta) and has the finite slope delta^(-1/2) at 0 where the
// exact root's slope is infinite, so that the force and its parameter
// sensitivities stay finite where the load pressure passes P_s (dp = 0).
// delta = kRootWidthFraction P_s; width 0 is the exact root (the bench
// generator's reference model).
//
// The record's sampled inputs are read between samples from natural cubic
// splines, and every sample interval is cut into RK4 sub-steps of at most
// max_step seconds, also at every zero of the valve command (where sign(U)
// and so the right-hand side's slope change: the event is located on the
// spline, not stepped over), so the simulated force does not depend on the
// record's sample rate (make_actuator_input_grid).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/model/actuator_params.hpp"

namespace raisc {

/// delta / P_s of the smoothed root (docs/actuator_fit.md "Model").
inline constexpr double kRootWidthFraction = 1e-3;
/// The largest load pressure |F| / A_p the model is used for, as a multiple
/// of P_s: the chamber pressures stay within [0, 2 P_s] (a relief valve
/// above supply), so a record beyond this is in the wrong unit or belongs
/// to another actuator (read_bench_csv refuses it).
inline constexpr double kMaxLoadPressureFactor = 2.0;
/// Default largest RK4 sub-step of the fit [s].
inline constexpr double kDefaultFitMaxStep = 1e-4;

template <class T>
struct ActuatorForceParams {
  T alpha;     ///< [N/m^5]
  T leakage;   ///< C_tp [m^5/(N s)]
  T cd_w;      ///< C_d w [m]
  double supply_pressure;  ///< P_s [Pa]
  double piston_area;      ///< A_p [m^2]
  double fluid_density;    ///< rho [kg/m^3]
  double root_width = kRootWidthFraction * supply_pressure;  ///< delta [Pa]; 0: exact root
};

/// The force model's parameters of an actuator (Cd_w = C_d w, delta from P_s).
inline ActuatorForceParams<double> force_params_of(const ActuatorParams& a) {
  return {a.alpha, a.leakage, a.orifice_coefficient(), a.supply_pressure, a.piston_area, a.fluid_density};
}

/// s(x) above; width 0: sgn(x) sqrt(|x|).
template <class T>
T smoothed_signed_sqrt(const T& x, double width) {
  using std::sqrt;
  if (width == 0.0) return x >= T(0.0) ? sqrt(x) : -sqrt(-x);
  return x / sqrt(sqrt(x * x + T(width * width)));
}

template <class T>
T actuator_force_rate(const ActuatorForceParams<T>& p, const T& f, double u, double v) {
  const double su = (u > 0.0) - (u < 0.0);
  const T dp = T(p.supply_pressure) - T(su / p.piston_area) * f;
  const T gain = T(p.piston_area / std::sqrt(p.fluid_density)) * p.cd_w * p.alpha;
  return gain * smoothed_signed_sqrt(dp, p.root_width) * T(u) - p.leakage * p.alpha * f -
         T(p.piston_area * p.piston_area * v) * p.alpha;
}

/// One RK4 sub-step: length h [s], inputs at its start, middle and end.
struct ActuatorSubstep {
  double h, u0, um, u1, v0, vm, v1;
};

/// The record's inputs cut into sub-steps, built once per record.
struct ActuatorInputGrid {
  std::vector<ActuatorSubstep> steps;
  /// steps done on reaching sample i (first[0] = 0, first[n-1] = steps.size()).
  std::vector<std::size_t> first;
  std::size_t valve_zero_crossings = 0;  ///< sign changes of U located
};

/// Sub-steps of at most max_step [s] (and at most 1 / stiffness(U) where
/// stiffness_per_m > 0: a bound on |d(dF/dt)/dF| per metre of |U| [1/(s m)]
/// plus stiffness_floor [1/s], so that RK4 stays inside its stability region
/// near dp = 0), cut at every located zero of U. Throws std::length_error
/// beyond max_substeps.
ActuatorInputGrid make_actuator_input_grid(const std::vector<double>& t, const std::vector<double>& u,
                                           const std::vector<double>& v, double max_step,
                                           double stiffness_per_m = 0.0, double stiffness_floor = 0.0,
                                           double max_substeps = 1e9);

/// |d(dF/dt)/dF| of the valve term per metre of |U| at its steepest (dp = 0,
/// slope delta^(-1/2) of the smoothed root): C_d w alpha / sqrt(rho delta)
/// [1/(s m)]. The leakage adds C_tp alpha [1/s].
inline double actuator_stiffness_per_m(const ActuatorForceParams<double>& p) {
  return p.cd_w * p.alpha / std::sqrt(p.fluid_density * std::max(p.root_width, 1.0));
}

/// Simulated force at samples first..last (out[j] = F at sample first + j),
/// starting from f0 at sample `first`.
template <class T>
void simulate_actuator_force(const ActuatorForceParams<T>& p, const ActuatorInputGrid& g, std::size_t first,
                             std::size_t last, const T& f0, T* out) {
  out[0] = f0;
  T f = f0;
  for (std::size_t i = first; i < last; ++i) {
    for (std::size_t s = g.first[i]; s < g.first[i + 1]; ++s) {
      const ActuatorSubstep& q = g.steps[s];
      const T k1 = actuator_force_rate(p, f, q.u0, q.v0);
      const T k2 = actuator_force_rate(p, f + T(0.5 * q.h) * k1, q.um, q.vm);
      const T k3 = actuator_force_rate(p, f + T(0.5 * q.h) * k2, q.um, q.vm);
      const T k4 = actuator_force_rate(p, f + T(q.h) * k3, q.u1, q.v1);
      f = f + T(q.h / 6.0) * (k1 + T(2.0) * (k2 + k3) + k4);
    }
    out[i + 1 - first] = f;
  }
}

}  // namespace raisc
