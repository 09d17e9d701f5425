#pragma once
// Identification of the hydraulic actuator from a bench record with Ceres
// (automatic differentiation). Model: simulate_actuator_force
// (core/model/actuator_force_model.hpp), single shooting over the whole
// record from a fitted initial force; residual = measured - simulated force,
// scaled by the record's force standard deviation. Fitted parameters are
// estimated in log scale, so they stay positive: alpha [N/m^5], C_tp
// [m^5/(N s)], Cd_w = C_d w [m]; every other actuator parameter is fixed
// (--fix). A Huber loss is applied per sample by iteratively reweighted least
// squares (weights min(1, c/|r|), re-solved until they settle).
//
// Standard errors come from ceres::Covariance on the log parameters, scaled
// by the residual variance 2 cost / (N - k). When the Jacobian is rank
// deficient (a record that does not excite a parameter: constant valve
// command, no piston motion) the result is status "not_identifiable" with
// the parameters involved, never a silent wrong fit.
#include <string>
#include <vector>

#include "core/model/actuator_params.hpp"
#include "optimize/fitting/bench_record.hpp"

namespace raisc {

struct ActuatorFitOptions {
  std::vector<std::string> fit = {"alpha", "C_tp", "Cd_w"};  ///< any subset
  ActuatorParams initial;           ///< start values and the fixed parameters
  double huber_scale = 0.0;         ///< 0: plain least squares; else Huber scale [N]
  int max_iterations = 200;

  std::string validate() const;
};

struct FittedParameter {
  std::string name;
  double value = 0.0;
  double std_error = 0.0;  ///< 0 when the covariance is not available
  double initial = 0.0;
};

/// A fit's outcome, printed by name (to_string).
enum class FitStatus { ok, not_identifiable, no_convergence };
const char* to_string(FitStatus s);

struct ActuatorFitResult {
  FitStatus status = FitStatus::ok;
  std::string message;
  std::vector<FittedParameter> parameters;
  double initial_force = 0.0;  ///< fitted F(t0) [N]
  double final_cost = 0.0;     ///< Ceres cost, 0.5 sum r^2 (scaled residuals)
  double residual_rms = 0.0;   ///< RMS of measured - simulated force [N]
  std::string termination;     ///< Ceres termination type
  int iterations = 0;
  ActuatorParams fitted;       ///< initial with the fitted values applied
};

ActuatorFitResult fit_actuator(const BenchRecord& r, const ActuatorFitOptions& o);

}  // namespace raisc
