#pragma once
// LQ / H2-optimal preview control of the linearised quarter car (the design
// `lqr` when the run has a road preview, docs/preview.md): the LQR of
// lqr.hpp's weights plus a feedforward of the road ahead. With the road
// velocity w = xf' known over [t, t + T] and white beyond it, the optimal
// control of J = E[z'Qz + 2 z'N F + R F^2] is (Tomizuka 1976; Hac 1992,
// "Optimal linear preview control of active vehicle suspension")
//
//   F = -K z - R^-1 B' r(t),   r(t) = int_0^T exp(Ac' s) P G w(t + s) ds
//
// with P, K, Ac = A - B K of the CARE (lqr_solution). The sensor gives
// heights, not slopes: on the previewed points x_i = x_f(t + i dt),
// i = 0..n (n dt = T), linear in between, w is constant on each interval
// and the integral is exact:
//
//   R^-1 B' r = sum_i m_i (x_{i+1} - x_i),
//   m_i = R^-1 B' Ac'^-1 (exp(Ac' (i+1) dt) - exp(Ac' i dt)) P G / dt,
//
// so F = -K z - sum_j c_j x_j with c_j = m_{j-1} - m_j (m_{-1} = m_n = 0):
// the weights sum to zero, so a constant height offset does nothing. F is
// realised by the force loop, like lqr's. The preview's reduction of the
// cost rate for a white road velocity of intensity phi is
//   phi int_0^T G'P exp(Ac s) B R^-1 B' exp(Ac' s) P G ds.
#include <memory>
#include <vector>

#include "core/control/lqr.hpp"
#include "core/control/preview_lqr_controller.hpp"

namespace raisc {

/// The feedforward weights c_j [N/m] on the previewed heights, j = 0..n,
/// points heights one every dt [s] (F_ff = -sum c_j x_j).
std::vector<double> preview_weights(const LqrSolution& s, const LinearQuarterCar& car, double dt, int points);

/// Stationary RMS responses of the preview LQ with an ideal force (F applied
/// exactly) and the exact (continuous) preview of horizon T [s]:
///  - on a white road velocity of two-sided intensity phi [m^2/s]: the
///    impulse response starts T before the impulse, so the covariance is
///    phi (int_{-T}^0 h h' dt + Y), the first part over the system [z; q]
///    (q = exp(-Ac' t) P G, the feedforward's state) stepped by exact
///    exponentials and summed by Simpson, Y the Lyapunov solution from
///    z(0) + G on;
///  - on the simulator's harmonics (harmonic_response's rule), with the
///    preview filter R^-1 B' (Ac' + jw)^-1 (exp(jw T) exp(Ac' T) - I) P G.
/// The ideal force has no lag, so no lead (PreviewParams::lead_s) is spent.
/// T = 0 gives h2_response / harmonic_response of the LQR's K. Throws
/// ConfigError for weights with no stabilising solution.
H2Response h2_preview_response(const VehicleParams& v, const LqrParams& p, double horizon, double phi);
H2Response harmonic_preview_response(const VehicleParams& v, const LqrParams& p, double horizon,
                                     const std::vector<Harmonic>& road);
/// J of lqr.hpp's weights from a response (what the LQ minimises).
double lqr_cost(const LqrParams& p, const H2Response& r);
/// The cost rate of the exact preview LQ on a white road velocity of
/// intensity phi: phi (G'PG - int_0^T G'P exp(Ac s) B R^-1 B' exp(Ac' s) P G ds),
/// the integral by composite Simpson on `intervals` (even) intervals.
double h2_preview_cost(const VehicleParams& v, const LqrParams& p, double horizon, double phi, int intervals = 2000);

/// The design `lqr` with preview_points > 0 (points heights, one every dt):
/// it acts `lead` points ahead of the wheel (the force loop's lag), so its
/// weights are preview_weights of points - lead heights from point lead on.
std::unique_ptr<Controller> make_preview_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a,
                                                        int points, int lead, double dt);

}  // namespace raisc
