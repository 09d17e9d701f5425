#pragma once
// The exact long-run RMS of the linear passive half and full car (V1-V4
// with k_n = 0 and F_a = 0) under harmonic roads (eq 5), the reference the
// simulator is held to (tests/vehicle_layout_test.cpp), as
// linear_passive_response.hpp is for the quarter car.
//
// Generalised coordinates q = [z, theta, phi, x_w,1 .. x_w,N]; for a
// harmonic of frequency f on a track, the wheels i on that track see
// A e^{j (2 pi f (t + lead_i) + Phi)}: (-w^2 M + j w C + K) Q = B R, solved
// per harmonic (Eigen). The tracks share eq (5)'s frequencies (an
// independent track differs in its phases), so at each frequency the
// wheels see every track's phasor; harmonics at distinct frequencies add
// in power.
#include <vector>

#include "core/model/vehicle_params.hpp"
#include "core/road/harmonic_road.hpp"

namespace raisc {

struct CarRms {
  double heave_acc = 0.0;  ///< RMS z_ddot [m/s^2]
  double pitch_acc = 0.0;  ///< RMS theta_ddot [rad/s^2]
  double roll_acc = 0.0;   ///< RMS phi_ddot [rad/s^2]
  double heave_acc_wk = 0.0;  ///< ISO 2631-1 Wk-weighted RMS z_ddot [m/s^2] (the analog weighting)
  double pitch_acc_we = 0.0;  ///< We-weighted RMS theta_ddot [rad/s^2]
  double roll_acc_we = 0.0;   ///< We-weighted RMS phi_ddot [rad/s^2]
  std::vector<double> stroke;           ///< per corner [m]
  std::vector<double> tire_load_ratio;  ///< per corner, against its own static load [-]
  std::vector<double> body_acc;         ///< the body over each corner [m/s^2]
  std::vector<double> force;            ///< per corner, under state feedback (car_state_feedback_rms) [N]
};

/// `tracks[k]`: the harmonics of track k (all on one frequency grid;
/// ConfigError if not); `track_of[i]`: the track under
/// corner i; `lead[i]`: how far ahead corner i is on its track [s]
/// (CarParams::lead_time). The layout is v.layout (half or full).
CarRms linear_car_rms(const VehicleParams& v, const std::vector<std::vector<Harmonic>>& tracks,
                      const std::vector<int>& track_of, const std::vector<double>& lead);

}  // namespace raisc
