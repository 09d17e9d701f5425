#pragma once
// The whole-vehicle LQR (design `car_lqr`, docs/vehicle.md "The whole-vehicle
// LQR"): full-state feedback on the linearised half or full car with ideal
// force actuators, every corner's force from every corner's state, realised
// by each corner's own force loop. The reference design of the coupled body
// (the per-corner designs see only their corner).
//
// Design state (N corners, nb = 2 body modes for the half car, 3 for the full):
//   x = [d (N strokes), m (nb), v_b (nb), v_w (N)]
// with m = P (d + e) the body's modal displacement from the road's
// least-squares plane (e the tyre deflections; P = (J'J)^-1 J', J the
// corners' kinematics of V1), v_b the body's modal velocities and v_w the
// wheels'. The design treats the road as that plane (its warp as zero),
// so e = J m - d; the road velocity enters through m' = v_b - P x_r'.
//
//   J = E[ z''^2 + (0.40 theta'')^2 + (0.63 phi'')^2 + w_stroke sum (d_i/0.08)^2
//          + w_tire sum S_c,i^2 + w_force sum (F_i/1500)^2 ]
//
// (the accelerations with ISO 2631-1's seat factors, as the vibration total
// value weighs them; the weights are lqr's keys). F = -K x.
#include <memory>

#include <Eigen/Dense>

#include "core/control/car_lqr_controller.hpp"
#include "core/control/controller.hpp"
#include "core/control/force_loop.hpp"
#include "core/control/lqr.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/linear_car_response.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

/// The linearised car (k_n = 0) in the design state above: x' = A x + B F + G x_r'.
struct LinearCar {
  int corners = 0, modes = 0;       ///< N, nb
  Eigen::MatrixXd A, B, G;          ///< n x n, n x N, n x N
  Eigen::MatrixXd J;                ///< N x nb: the body's displacement over each corner per mode
  Eigen::MatrixXd P;                ///< nb x N: (J'J)^-1 J'
  Eigen::MatrixXd acc_x, acc_f;     ///< the body's modal accelerations: acc_x x + acc_f F
  Eigen::MatrixXd tire_x;           ///< N x n: the tyre deflections e = J m - d per state
  Eigen::VectorXd tire_load;        ///< k_t,i / F_st,i [1/m]
  int size() const { return 2 * corners + 2 * modes; }
};
/// Throws ConfigError for the quarter layout.
LinearCar linear_car(const VehicleParams& v);

/// K (N x n) of F = -K x; throws ConfigError when the Riccati equation has
/// no stabilising solution.
Eigen::MatrixXd car_lqr_gain(const VehicleParams& v, const LqrParams& p);

/// The exact long-run RMS of the linear car (k_n = 0) under state feedback
/// F = -K x with ideal force actuators on one harmonic road (eq 5) under
/// both tracks, corner i `lead[i]` seconds ahead on it: the road is then a
/// plane under the wheels (the design model's assumption holds exactly).
/// Each output is sum_K |H_y(j w_K)|^2 A_K^2 / 2, H_y = c_y (jw I - (A - B K))^-1 G R(jw),
/// R_i = jw e^{jw lead_i}. Throws ConfigError when A - B K is not stable.
CarRms car_state_feedback_rms(const VehicleParams& v, const Eigen::MatrixXd& k, const std::vector<Harmonic>& road,
                              const std::vector<double>& lead);

/// The design `car_lqr` (a half or full car's vehicle: ConfigError for the
/// quarter layout).
std::unique_ptr<Controller> make_car_lqr_controller(const LqrParams& p, const VehicleParams& v, const ActuatorParams& a);

}  // namespace raisc
