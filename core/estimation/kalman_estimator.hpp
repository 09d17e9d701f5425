#pragma once
// Discrete Kalman filter on the linearised quarter car (eq 1-2 with the
// cubic spring term dropped), with the actuator force as a known input and
// the road velocity as white process noise.
//
// State x = [d, v_b, e, v_w, b_b, b_w]: stroke d = x_b - x_w [m], body velocity
// [m/s], tyre deflection e = x_w - x_f [m], wheel velocity [m/s]:
//   d'   = v_b - v_w
//   v_b' = (-k_s d - c_p (v_b - v_w) + F) / m_b
//   e'   = v_w - xf'                      xf' white, two-sided intensity Phi
//   v_w' = ( k_s d + c_p (v_b - v_w) - k_t e - F) / m_w
// Phi follows from ISO 8608 at speed v for waviness 2: the road velocity's
// one-sided PSD is 4 pi^2 G_q(n0) n0^2 v, so Phi = 2 pi^2 G_q(n0) n0^2 v
// [m^2/s] (times `road_intensity_scale`).
// plus two bias states b_b, b_w (random walks of intensity `bias_intensity`
// [(m/s^2)^2/s]): the constant offsets of the body and wheel accelerometer
// channels, each including the load-pressure bias seen through 1/m_b and
// 1/m_w (they enter the same equations and cannot be told apart). Without
// them a biased accelerometer gives a constant error of the stroke-rate
// estimate, which a law with integral action (HOSM-NSTSM) turns into a
// stroke drift to the bump stop (measured; docs/sensors.md).
// Measurements y = C x + D F + noise: body acceleration v_b' + b_b, wheel
// acceleration v_w' + b_w, stroke d (those fitted), with R = noise^2 +
// q^2/12 (quantisation step q). Discretised exactly at the controller
// period (zero-order hold on F; Van Loan for Q); the steady-state gain K
// and covariances come from the filter's discrete algebraic Riccati
// equation. Sensor delay and band-limiting are not modelled by the filter.
#include <Eigen/Dense>

#include "core/model/vehicle_params.hpp"

namespace raisc {

class QuarterCarKalman {
 public:
  struct Channels {
    bool body_acc = true, wheel_acc = true, stroke = true;
    double r_body_acc = 1e-4, r_wheel_acc = 1e-4, r_stroke = 1e-10;  ///< measurement variances
    double bias_intensity = 1e-3;  ///< random-walk intensity of the accelerometer bias states [(m/s^2)^2/s]; 0: no bias states
  };
  static constexpr int kStates = 6;
  using Vec = Eigen::Matrix<double, kStates, 1>;
  using Mat = Eigen::Matrix<double, kStates, kStates>;
  /// Up to three measurements, sized at run time without heap allocation.
  using YVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  using CMat = Eigen::Matrix<double, Eigen::Dynamic, kStates, Eigen::RowMajor, 3, kStates>;
  using KMat = Eigen::Matrix<double, kStates, Eigen::Dynamic, 0, kStates, 3>;
  using RMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  /// Throws ConfigError when no channel is fitted or the recursion does not converge.
  QuarterCarKalman(const VehicleParams& v, double period, double road_intensity, const Channels& ch);

  /// One step: predict with the previous force, correct with y (entries of
  /// the fitted channels, in the order body_acc, wheel_acc, stroke).
  void update(const YVec& y, double force);
  const Vec& state() const { return x_; }
  const Mat& covariance() const { return P_; }           ///< steady-state a-posteriori
  const Mat& prior_covariance() const { return Pm_; }    ///< steady-state a-priori
  const KMat& gain() const { return K_; }
  const Mat& Ad() const { return Ad_; }
  const Vec& Bd() const { return Bd_; }
  const Mat& Qd() const { return Qd_; }
  const CMat& C() const { return C_; }
  const YVec& D() const { return D_; }
  const RMat& R() const { return R_; }
  /// Continuous-time model (for tests).
  static void continuous(const VehicleParams& v, Eigen::Matrix4d& A, Eigen::Vector4d& B, Eigen::Vector4d& G);

 private:
  Mat Ad_, Qd_, P_, Pm_;
  Vec Bd_, x_ = Vec::Zero();
  CMat C_;
  KMat K_;
  RMat R_;
  YVec D_;
  double last_force_ = 0.0;
};

}  // namespace raisc
