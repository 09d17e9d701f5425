#pragma once
// The fit-actuator workflow: the hydraulic actuator's alpha, C_tp and
// Cd_w fitted to a bench record with Ceres (optimize/fitting). `raisc
// fit-actuator` fits a recorded CSV; a study's `kind: fit-actuator` stage
// fits a synthetic bench test of its actuator from a start off by
// `initial_factor`. Both write the same files (add_fit_files):
//   report    parameter, initial, fitted, std_error, true, relative_error,
//             status (true and relative error empty without a truth)
//   actuator  the fitted `actuator:` section as YAML, usable by --config
//             and a stage's actuator_from (not written when the record does
//             not identify the parameters)
#include <optional>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/io/atomic_file.hpp"
#include "optimize/fitting/actuator_fit.hpp"

namespace raisc {

/// The synthetic bench test's keys (bench-data's flags; a fit stage's
/// fit: section): record, sample_rate, command_amplitude,
/// velocity_amplitude, noise, bench_seed.
void describe_bench(SyntheticBenchOptions& b, FieldRegistry& r);
/// The fitted parameters' key `fit` (a list of alpha, C_tp, Cd_w).
void describe_fitted(std::vector<std::string>& fit, FieldRegistry& r);
/// The start's key `initial_factor`: truth x factor for alpha and Cd_w,
/// truth / factor for C_tp (1: start at the configured actuator).
void describe_initial_factor(double& factor, FieldRegistry& r);
/// `a` with alpha and Cd_w x factor and C_tp / factor.
ActuatorParams scaled_start(const ActuatorParams& a, double factor);

/// A fit stage's section: the bench test, the fitted parameters and the
/// start (truth x initial_factor for alpha and Cd_w, truth / factor for C_tp).
struct FitStageOptions {
  SyntheticBenchOptions bench;
  std::vector<std::string> fit = {"alpha", "C_tp", "Cd_w"};
  double initial_factor = 3.0;
  void describe(FieldRegistry& r);
  std::string validate() const;
  /// The fit's start and fixed values for a true actuator.
  ActuatorFitOptions fit_options(const ActuatorParams& truth) const;
};

struct FittedActuator {
  std::string source;        ///< what was fitted, for the YAML header
  std::size_t samples = 0;
  std::string force_source;
  ActuatorFitResult result;
  std::optional<ActuatorParams> truth;
};

FittedActuator fit_actuator_record(const BenchRecord& record, const ActuatorFitOptions& o, const std::string& source,
                                   std::optional<ActuatorParams> truth = std::nullopt);

/// The fit's value of a fitted parameter name (alpha, C_tp, Cd_w) of `a`.
double fitted_value(const ActuatorParams& a, const std::string& name);

struct FitFiles {
  std::string report, actuator;  ///< "" = not written
};

void add_fit_files(AtomicFileSet& files, const FitFiles& paths, const FittedActuator& f);

/// `actuator:` with every key of `a`, as YAML (a --config fragment).
std::string actuator_section_text(const ActuatorParams& a);

/// The YAML header lines (status, cost, residual, each parameter).
std::string fit_summary(const FittedActuator& f);

}  // namespace raisc
