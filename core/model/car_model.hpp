#pragma once
// The half and full car (docs/vehicle.md "Model"): a rigid body in heave z,
// pitch theta and roll phi (full car) on N corners (2: front, rear; 4:
// front left, front right, rear left, rear right), each corner the paper's
// corner of eqs 1, 2, 6, 7 between the body over it and its own wheel.
//
//   z_i = z + x_i theta + y_i phi,  v_i = z_dot + x_i theta_dot + y_i phi_dot   (V1)
//   d_i = z_i - x_w,i   (stroke),   F_s,i = k_s d_i + k_n d_i^3 + c_p (v_i - x_w,i_dot)
//         + k_arb (d_i - d_j)       (full car, j the other corner of i's axle)    (V2)
//   F_i = F_a,i - F_s,i             (up on the body at corner i)
//   M z_ddot = sum F_i,  I_yy theta_ddot = sum x_i F_i,  I_xx phi_ddot = sum y_i F_i (V3)
//   m_w,i x_w,i_ddot = -F_i - k_t,i (x_w,i - x_r,i)                               (V4)
//   dF_a,i/dt = lambda_1(F_a,i, U_i) U_i - C_tp alpha F_a,i - A_p^2 alpha (v_i - x_w,i_dot)  (6-7)
//
// x_r,i is the road under wheel i. Units m, rad, m/s, rad/s, N, s;
// displacements from static equilibrium (gravity cancels, as in eq 1).
#include <array>
#include <type_traits>

#include "core/model/actuator_params.hpp"
#include "core/model/quarter_car.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// One value per corner (roads, valve commands); not deduced (T and N come
/// from the coefficients).
template <class T, int N>
using CarRoads = std::type_identity_t<std::array<T, static_cast<std::size_t>(N)>>;

/// The state of an N-corner car (a struct of T members only, for the lanes).
template <class T, int N>
struct CarStateT {
  T z{}, vz{}, th{}, vth{}, ph{}, vph{};  ///< heave [m], pitch [rad], roll [rad] and their rates
  T xw[N]{}, vw[N]{}, fa[N]{};           ///< each wheel [m, m/s] and actuator force [N]
};

/// An N-corner car's coefficients (one lane's when T is double).
template <class T, int N>
struct CarCoeffs {
  T inv_m, inv_iyy, inv_ixx;       ///< 1/M [1/kg], 1/I_yy, 1/I_xx [1/(kg m^2)] (0 for the half car)
  T x[N], y[N];                    ///< corner positions from the CG [m]
  T arb[N];                        ///< anti-roll rate of the corner's axle [N/m] (full car)
  T ks[N], kn[N], cp[N], kt[N];    ///< each corner's k_s, k_n, c_p, k_t
  T inv_mw[N];                     ///< 1/m_w [1/kg]
  T kt_over_fst[N];                ///< k_t / F_st,i, F_st,i the corner's own static tyre load [1/m]
  T valve_k[N], ps[N], inv_ap[N];  ///< each corner's valve (PlantCoeffs)
  T leak[N], hyd_k[N];
};

/// The accelerations of a state (V3, V4): body heave, pitch, roll and each wheel.
template <class T, int N>
struct CarAccT {
  T z{}, th{}, ph{};
  T w[N]{};
  T fs[N]{};  ///< F_s,i of V2 [N], for the actuator's own law
  T dv[N]{};  ///< the stroke rates [m/s]
};

/// Corner i's stroke [m] and stroke rate [m/s] (V1).
template <class T, int N>
RAISC_KERNEL T car_stroke(const CarCoeffs<T, N>& c, const CarStateT<T, N>& s, int i) {
  T zi = s.z + c.x[i] * s.th;
  if constexpr (N == 4) zi = zi + c.y[i] * s.ph;
  return zi - s.xw[i];
}
template <class T, int N>
RAISC_KERNEL T car_body_vel(const CarCoeffs<T, N>& c, const CarStateT<T, N>& s, int i) {
  T vi = s.vz + c.x[i] * s.vth;
  if constexpr (N == 4) vi = vi + c.y[i] * s.vph;
  return vi;
}

/// Corner i's S_c = k_t |x_w - x_r| / F_st,i against its own static load [-].
template <class T, int N>
RAISC_KERNEL T car_tire_load_ratio(const CarCoeffs<T, N>& c, const CarStateT<T, N>& s, const CarRoads<T, N>& xr, int i) {
  return simd::abs(s.xw[i] - xr[static_cast<std::size_t>(i)]) * c.kt_over_fst[i];
}

/// The accelerations of state s over the roads xr (V1-V4).
template <bool kActuator, class T, int N>
RAISC_KERNEL CarAccT<T, N> car_acc(const CarCoeffs<T, N>& c, const CarStateT<T, N>& s, const CarRoads<T, N>& xr) {
  CarAccT<T, N> a;
  T d[N];
  for (int i = 0; i < N; ++i) {
    d[i] = car_stroke(c, s, i);
    a.dv[i] = car_body_vel(c, s, i) - s.vw[i];
    a.fs[i] = c.ks[i] * d[i] + c.kn[i] * d[i] * d[i] * d[i] + c.cp[i] * a.dv[i];
  }
  if constexpr (N == 4)
    for (int i = 0; i < N; ++i) a.fs[i] = a.fs[i] + c.arb[i] * (d[i] - d[i ^ 1]);
  T f[N];
  for (int i = 0; i < N; ++i) {
    f[i] = 0.0 - a.fs[i];
    if constexpr (kActuator) f[i] = f[i] + s.fa[i];
    a.w[i] = (0.0 - f[i] - c.kt[i] * (s.xw[i] - xr[i])) * c.inv_mw[i];
  }
  // The full car sums by axle: a symmetric car on identical tracks then
  // gives exactly twice the half car's sums (the same bits after 1/M).
  if constexpr (N == 2) {
    a.z = (f[0] + f[1]) * c.inv_m;
    a.th = (c.x[0] * f[0] + c.x[1] * f[1]) * c.inv_iyy;
  } else {
    a.z = ((f[0] + f[1]) + (f[2] + f[3])) * c.inv_m;
    a.th = ((c.x[0] * f[0] + c.x[1] * f[1]) + (c.x[2] * f[2] + c.x[3] * f[3])) * c.inv_iyy;
    a.ph = ((c.y[0] * f[0] + c.y[1] * f[1]) + (c.y[2] * f[2] + c.y[3] * f[3])) * c.inv_ixx;
  }
  return a;
}

/// The valve law of corner i (plant_lambda1 on that corner's valve).
template <class T, int N>
RAISC_KERNEL T car_lambda1(const CarCoeffs<T, N>& c, int i, T fa, T u) {
  return valve_lambda1(c.valve_k[i], c.ps[i], c.inv_ap[i], fa, u);
}

template <bool kActuator, class T, int N>
RAISC_KERNEL CarStateT<T, N> car_derivative(const CarCoeffs<T, N>& c, const CarStateT<T, N>& s, const CarRoads<T, N>& xr,
                                            const CarRoads<T, N>& u) {
  const CarAccT<T, N> a = car_acc<kActuator>(c, s, xr);
  CarStateT<T, N> r;
  r.z = s.vz, r.vz = a.z, r.th = s.vth, r.vth = a.th;
  if constexpr (N == 4) r.ph = s.vph, r.vph = a.ph;
  for (int i = 0; i < N; ++i) {
    r.xw[i] = s.vw[i];
    r.vw[i] = a.w[i];
    if constexpr (kActuator)
      r.fa[i] = car_lambda1(c, i, s.fa[i], u[i]) * u[i] - c.leak[i] * s.fa[i] - c.hyd_k[i] * a.dv[i];
  }
  return r;
}

/// One classical RK4 step of h [s], the valves u held, the roads at t,
/// t + h/2, t + h.
template <bool kActuator, class T, int N>
RAISC_KERNEL void car_rk4_step(const CarCoeffs<T, N>& c, CarStateT<T, N>& s, const CarRoads<T, N>& xr0,
                               const CarRoads<T, N>& xrm, const CarRoads<T, N>& xr1, const CarRoads<T, N>& u, double h) {
  auto axpy = [](const CarStateT<T, N>& x, double a, const CarStateT<T, N>& k) {
    CarStateT<T, N> r;
    r.z = x.z + a * k.z, r.vz = x.vz + a * k.vz, r.th = x.th + a * k.th, r.vth = x.vth + a * k.vth;
    r.ph = x.ph + a * k.ph, r.vph = x.vph + a * k.vph;
    for (int i = 0; i < N; ++i) r.xw[i] = x.xw[i] + a * k.xw[i], r.vw[i] = x.vw[i] + a * k.vw[i], r.fa[i] = x.fa[i] + a * k.fa[i];
    return r;
  };
  const CarStateT<T, N> k1 = car_derivative<kActuator>(c, s, xr0, u);
  const CarStateT<T, N> k2 = car_derivative<kActuator>(c, axpy(s, 0.5 * h, k1), xrm, u);
  const CarStateT<T, N> k3 = car_derivative<kActuator>(c, axpy(s, 0.5 * h, k2), xrm, u);
  const CarStateT<T, N> k4 = car_derivative<kActuator>(c, axpy(s, h, k3), xr1, u);
  const double w = h / 6.0;
  auto inc = [w](T& x, T a, T b, T cc, T d) { x = x + w * (a + 2.0 * (b + cc) + d); };
  inc(s.z, k1.z, k2.z, k3.z, k4.z), inc(s.vz, k1.vz, k2.vz, k3.vz, k4.vz);
  inc(s.th, k1.th, k2.th, k3.th, k4.th), inc(s.vth, k1.vth, k2.vth, k3.vth, k4.vth);
  if constexpr (N == 4) inc(s.ph, k1.ph, k2.ph, k3.ph, k4.ph), inc(s.vph, k1.vph, k2.vph, k3.vph, k4.vph);
  for (int i = 0; i < N; ++i) {
    inc(s.xw[i], k1.xw[i], k2.xw[i], k3.xw[i], k4.xw[i]);
    inc(s.vw[i], k1.vw[i], k2.vw[i], k3.vw[i], k4.vw[i]);
    if constexpr (kActuator) inc(s.fa[i], k1.fa[i], k2.fa[i], k3.fa[i], k4.fa[i]);
  }
}

/// A half (N = 2) or full (N = 4) car: its coefficients from the vehicle
/// and actuator parameters (every corner carries `actuator`).
template <int N>
class CarModel {
 public:
  /// Throws ConfigError when the parameters are invalid or the layout has
  /// other than N corners.
  CarModel(const VehicleParams& vehicle, const ActuatorParams& actuator);
  const VehicleParams& vehicle() const { return v_; }
  const ActuatorParams& actuator() const { return a_; }
  const CarCoeffs<double, N>& coeffs() const { return c_; }

 private:
  VehicleParams v_;
  ActuatorParams a_;
  CarCoeffs<double, N> c_;
};

extern template class CarModel<2>;
extern template class CarModel<4>;

}  // namespace raisc
