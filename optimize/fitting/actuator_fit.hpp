#pragma once
// Identification of the hydraulic actuator from a bench record with Ceres
// (automatic differentiation). Model: simulate_actuator_force
// (core/model/actuator_force_model.hpp: the inputs read between samples from
// cubic splines, RK4 sub-steps of at most max_step, the valve command's
// zeros located, the signed root smoothed over delta = 1e-3 P_s), so the fit
// does not depend on the record's sample rate.
//
// Shooting: single (one initial force F(t0) fitted with the parameters) or
// multiple (`segments` S: each segment of the record starts from its own
// fitted force, and the force at a segment's end minus the next segment's
// start is a residual of weight continuity_weight). Residual = measured -
// simulated force divided by the record's force standard deviation. The
// fitted parameters are estimated in log scale, so they stay positive:
// alpha [N/m^5], C_tp [m^5/(N s)], Cd_w = C_d w [m]; every other actuator
// parameter is fixed. A Huber loss is applied per sample by iteratively
// reweighted least squares (weights min(1, c/|r|)); samples whose weight ends
// below 0.1 are reported as outliers.
//
// Standard errors and weak directions come from the SVD of the Jacobian in
// the log parameters after the initial forces are projected out, scaled by
// the residual variance: a direction is weak when its singular value is below
// 1e-8 of the largest (numerically singular) or the standard deviation of the
// log-parameter combination along it exceeds weak_threshold. A parameter
// loading a weak direction by more than 0.1 is reported weak; the others keep
// their values and standard errors (docs/actuator_fit.md "Weak directions").
#include <cstddef>
#include <string>
#include <vector>

#include "core/model/actuator_force_model.hpp"
#include "core/model/actuator_params.hpp"
#include "optimize/fitting/bench_record.hpp"

namespace raisc {

struct ActuatorFitOptions {
  std::vector<std::string> fit = {"alpha", "C_tp", "Cd_w"};  ///< any subset
  ActuatorParams initial;           ///< start values and the fixed parameters
  double huber_scale = 0.0;         ///< 0: plain least squares; else Huber scale [N]
  int max_iterations = 200;
  int segments = 1;                 ///< multiple shooting segments (1: single shooting)
  double max_step = kDefaultFitMaxStep;  ///< largest RK4 sub-step [s]
  double continuity_weight = 1e3;   ///< weight of a segment's continuity residual [-]
  double weak_threshold = 0.25;     ///< std of a log-parameter combination above which it is weak [-]

  std::string validate() const;
};

struct FittedParameter {
  std::string name;
  double value = 0.0;
  double std_error = 0.0;     ///< valid when has_std_error
  bool has_std_error = false; ///< false: the parameter lies in a singular direction
  double initial = 0.0;
  bool weak = false;          ///< loads a weak direction by more than 0.1
};

/// A direction in the fitted log parameters that the record does not fix.
struct WeakDirection {
  std::vector<double> loadings;   ///< unit vector over ActuatorFitOptions::fit
  double relative_singular_value; ///< its singular value / the largest
  double log_std;                 ///< std of the combination (inf when singular)
  std::string text;               ///< "0.71 alpha - 0.70 C_tp"
};

/// A sample the Huber loss down-weighted below 0.1.
struct FitOutlier {
  std::size_t sample;
  double time, measured, simulated, weight;
};

/// A fit's outcome, printed by name (to_string).
enum class FitStatus { ok, partly_identified, not_identifiable, no_convergence, model_mismatch };
const char* to_string(FitStatus s);
/// ok and partly_identified give a usable actuator file.
bool usable(FitStatus s);

struct ActuatorFitResult {
  FitStatus status = FitStatus::ok;
  std::string message;
  std::vector<FittedParameter> parameters;
  std::vector<WeakDirection> weak_directions;
  std::vector<FitOutlier> outliers;
  double initial_force = 0.0;          ///< fitted F(t0) [N]
  std::vector<double> segment_forces;  ///< fitted start force of each segment [N]
  double final_cost = 0.0;     ///< Ceres cost, 0.5 sum r^2 (scaled residuals)
  double residual_rms = 0.0;   ///< RMS of measured - simulated force [N]
  double explained = 0.0;      ///< 1 - residual variance / force variance [-]
  double max_continuity_gap = 0.0;  ///< largest |F_end(segment) - F_start(next)| [N]
  std::string termination;     ///< Ceres termination type
  int iterations = 0;
  std::size_t substeps = 0;              ///< RK4 sub-steps per simulation of the record
  int grid_rebuilds = 0;                 ///< sub-step grids rebuilt for the fitted stiffness
  std::size_t valve_zero_crossings = 0;  ///< located sign changes of U
  std::size_t pressure_sign_changes = 0; ///< sign changes of dp along the fitted force
  ActuatorParams fitted;       ///< initial with the fitted values applied
};

ActuatorFitResult fit_actuator(const BenchRecord& r, const ActuatorFitOptions& o);

/// The fit's value of a fitted parameter name (alpha, C_tp, Cd_w) of `a`,
/// and `a` with it set.
double fitted_value(const ActuatorParams& a, const std::string& name);
void set_fitted_value(ActuatorParams& a, const std::string& name, double value);
/// `a` with alpha and Cd_w x factor and C_tp / factor: the convention of a
/// fit's start (initial_factor) and of a synthetic record's truth
/// (truth_factor) against a nominal actuator.
ActuatorParams scaled_start(const ActuatorParams& a, double factor);

}  // namespace raisc
