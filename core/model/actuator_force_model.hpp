#pragma once
// The actuator's force dynamics alone (eq 6-7 read as force dynamics, the
// plant's signed valve flow), integrated over a bench record: the one
// implementation shared by the synthetic bench generator and the Ceres fit,
// templated on the scalar so that Ceres' Jets flow through it.
//
//   dF/dt = A_p (C_d w) alpha / sqrt(rho) sgn(dp) sqrt(|dp|) U
//           - C_tp alpha F - A_p^2 alpha v,       dp = P_s - sign(U) F / A_p
//
// The inputs U [m] and v = xb' - xw' [m/s] are sampled at the record's
// times and taken as linear between samples; each interval is one classical
// RK4 step (the input at the midpoint is the mean of its ends).
#include <cmath>
#include <vector>

namespace raisc {

template <class T>
struct ActuatorForceParams {
  T alpha;     ///< [N/m^5]
  T leakage;   ///< C_tp [m^5/(N s)]
  T cd_w;      ///< C_d w [m]
  double supply_pressure;  ///< P_s [Pa]
  double piston_area;      ///< A_p [m^2]
  double fluid_density;    ///< rho [kg/m^3]
};

namespace detail {
template <class T>
T signed_sqrt(const T& x) {
  using std::sqrt;
  // Smooth enough for the fit: |dp| never reaches 0 on a sane record.
  return x >= T(0.0) ? sqrt(x) : -sqrt(-x);
}
}  // namespace detail

template <class T>
T actuator_force_rate(const ActuatorForceParams<T>& p, const T& f, double u, double v) {
  const double su = (u > 0.0) - (u < 0.0);
  const T dp = T(p.supply_pressure) - T(su / p.piston_area) * f;
  const T gain = T(p.piston_area / std::sqrt(p.fluid_density)) * p.cd_w * p.alpha;
  return gain * detail::signed_sqrt(dp) * T(u) - p.leakage * p.alpha * f -
         T(p.piston_area * p.piston_area * v) * p.alpha;
}

/// Simulated force at every sample time, starting from f0 at t[0].
template <class T>
void simulate_actuator_force(const ActuatorForceParams<T>& p, const std::vector<double>& t,
                             const std::vector<double>& u, const std::vector<double>& v, const T& f0,
                             std::vector<T>& out) {
  const std::size_t n = t.size();
  out.resize(n);
  if (n == 0) return;
  out[0] = f0;
  T f = f0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    const double um = 0.5 * (u[i] + u[i + 1]), vm = 0.5 * (v[i] + v[i + 1]);
    const T k1 = actuator_force_rate(p, f, u[i], v[i]);
    const T k2 = actuator_force_rate(p, f + T(0.5 * h) * k1, um, vm);
    const T k3 = actuator_force_rate(p, f + T(0.5 * h) * k2, um, vm);
    const T k4 = actuator_force_rate(p, f + T(h) * k3, u[i + 1], v[i + 1]);
    f = f + T(h / 6.0) * (k1 + T(2.0) * (k2 + k3) + k4);
    out[i + 1] = f;
  }
}

}  // namespace raisc
