#pragma once
// I-HOSM's law (ihosm.hpp, docs/controllers.md) written once as a template
// over the value type: T = double for IhosmController, a lane vector for
// the closed loop in lanes (one scenario, with its own gains, per lane). Only
// + - * /, sqrt and selects, so both paths give the same bits.
#include "core/control/force_loop.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// The law's gains and the design model's constants it reads.
template <class T>
struct IhosmCoeffs {
  T k1, c1, k_x;             ///< tuned: body loop [1/s], integral weight [1/s], centring spring [N/m]
  T k3, k4;                  ///< super-twisting gains 1.5 sqrt(L), 1.1 L of the tuned bound L
  T k2, force_limit;         ///< integral weight of the force loop [1/s], |F_d| limit [N]
  T mb, ks, kn, cp;          ///< design model [kg, N/m, N/m^3, N s/m]
  T leak, hyd_k;             ///< C_tp alpha [1/s], A_p^2 alpha
  T valve_k, ps, inv_ap;     ///< valve coefficient of eq (35), P_s [Pa], 1/A_p [1/m^2]
};

/// The law's integrals: q = int xb' dt [m], int z dt [N s], int sign(sigma) dt [s].
template <class T>
struct IhosmStateT {
  T q{}, iz{}, isg{};
};

/// Valve opening U [m] at stroke x1 [m], stroke rate x2 [m/s], body
/// velocity vb [m/s] and force fa [N]; advances the integrals over the
/// sample period dt [s] (forward Euler, the command held in between).
template <class T>
RAISC_KERNEL T ihosm_command(const IhosmCoeffs<T>& c, T x1, T x2, T vb, T fa, double dt, IhosmStateT<T>& s) {
  using namespace simd;
  const T fs = c.ks * x1 + c.kn * x1 * x1 * x1;
  const T ab = (fa - fs - c.cp * x2) / c.mb;  // body acceleration on the model
  const T s1 = vb + c.c1 * s.q;
  const T fd_raw = fs - c.mb * (c.c1 * vb + c.k1 * s1) - c.k_x * x1;
  // std::clamp(F_d, -limit, limit): (v < lo) ? lo : (hi < v) ? hi : v
  const T fd = select(fd_raw < -c.force_limit, -c.force_limit, select(c.force_limit < fd_raw, c.force_limit, fd_raw));
  // F_d' on the model: s1' = ab + c1 xb', F_s' = (k_s + 3 k_n x1^2) x1'; 0 while F_d is limited.
  const T fd_dot = select(abs(fd_raw) < c.force_limit,
                          (c.ks + 3.0 * c.kn * x1 * x1) * x2 - c.mb * ((c.c1 + c.k1) * ab + c.k1 * c.c1 * vb) - c.k_x * x2,
                          T{});
  const T z = fa - fd;
  const T sigma = z + c.k2 * s.iz;
  const T sg = sign(sigma);
  const T n = c.leak * fa + c.hyd_k * x2 + fd_dot - c.k2 * z - c.k3 * sqrt(abs(sigma)) * sg - c.k4 * s.isg;
  const T lam = model_lambda1(c.valve_k, c.ps, c.inv_ap, fa, n);
  s.q = s.q + dt * vb;
  s.iz = s.iz + dt * z;
  s.isg = s.isg + dt * sg;
  return n / lam;
}

}  // namespace raisc
