#pragma once
// Exact frequency response of the linear passive quarter car (eq 1 with
// k_n = 0 and F_a = 0) to the road input x_f:
//
//   [-w^2 m_b + jw c_p + k_s      -(jw c_p + k_s)          ] [X_b]   [ 0      ]
//   [-(jw c_p + k_s)     -w^2 m_w + jw c_p + k_s + k_t      ] [X_w] = [ k_t X_f]
//
// and the long-run RMS of an output under the harmonic road of eq (5):
// sqrt( sum_K |H(f_K)|^2 A_K^2 / 2 ). This is the reference the simulator is
// held to (docs/derivations.md "Road", the linear check).
#include <complex>
#include <vector>

#include "core/model/vehicle_params.hpp"
#include "core/road/harmonic_road.hpp"

namespace raisc {

struct PassiveResponse {
  std::complex<double> body_acc;         ///< xb_ddot / x_f [1/s^2]
  std::complex<double> stroke;           ///< (x_b - x_w) / x_f [-]
  std::complex<double> tire_deflection;  ///< (x_w - x_f) / x_f [-]
  std::complex<double> wheel_acc;        ///< xw_ddot / x_f [1/s^2]
};

PassiveResponse linear_passive_response(const VehicleParams& v, double f_hz);

struct PassiveRms {
  double body_acc = 0.0;          ///< [m/s^2]
  double stroke = 0.0;            ///< [m]
  double tire_load_ratio = 0.0;   ///< RMS S_c [-]
  double wheel_acc = 0.0;         ///< [m/s^2]
};

/// Long-run RMS of the linear passive car under a sum of harmonics.
PassiveRms linear_passive_rms(const VehicleParams& v, const std::vector<Harmonic>& road);

}  // namespace raisc
