#pragma once
// The fit-actuator workflow: the hydraulic actuator's alpha, C_tp and
// Cd_w fitted to a bench record with Ceres (optimize/fitting). `raisc
// fit-actuator` fits a recorded CSV; a study's `kind: fit-actuator` stage
// fits a synthetic bench test of its actuator from a start off by
// `initial_factor`. Both write the same files (add_fit_files):
//   report    parameter, initial, fitted, std_error, expected_std_error,
//             true, relative_error, status (ok | weak); expected errors empty
//             without a design, true and relative error without a truth,
//             a std_error empty only for a parameter in a singular direction
//   actuator  the fitted `actuator:` section as YAML, usable by --config
//             and a stage's actuator_from, with a top-level `weak:` list of
//             the parameters the record did not determine (not written
//             when nothing is identifiable or the fit failed)
//   outliers  sample, time_s, measured_N, simulated_N, weight: the samples
//             the Huber loss down-weighted below 0.1
// `raisc design-bench` writes a design file (design_text): `bench:` with the
// bench-data keys, `expected:` with the Cramer-Rao standard errors.
#include <optional>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/io/atomic_file.hpp"
#include "optimize/fitting/actuator_fit.hpp"
#include "optimize/fitting/bench_design.hpp"

namespace raisc {

/// The synthetic bench test's keys (bench-data's flags; a fit stage's
/// fit: section; a design file's bench: section): record, sample_rate,
/// command_amplitude, chirp_low, chirp_high, stroke, piston_frequency,
/// noise, force_noise, glitches, glitch_size, bench_seed.
void describe_bench(SyntheticBenchOptions& b, FieldRegistry& r);
/// The bench's limits (design-bench's flags; a fit stage's keys with design: true).
void describe_bench_limits(BenchLimits& l, FieldRegistry& r);
/// The fit's method keys: loss (huber scale), segments, max_step, weak_threshold.
void describe_fit_method(ActuatorFitOptions& o, FieldRegistry& r);
/// The fitted parameters' key `fit` (a list of alpha, C_tp, Cd_w).
void describe_fitted(std::vector<std::string>& fit, FieldRegistry& r);
/// The start's key `initial_factor`: truth x factor for alpha and Cd_w,
/// truth / factor for C_tp (1: start at the configured actuator).
void describe_initial_factor(double& factor, FieldRegistry& r);

/// A fit stage's section: the bench test, the fitted parameters and the
/// start (truth x initial_factor for alpha and Cd_w, truth / factor for C_tp).
struct FitStageOptions {
  SyntheticBenchOptions bench;
  std::vector<std::string> fit = {"alpha", "C_tp", "Cd_w"};
  double initial_factor = 3.0;
  /// The synthetic record's true actuator: the stage's with alpha and Cd_w x
  /// factor and C_tp / factor (1: the stage's own); the design and the fit's
  /// start stay at the stage's actuator, so the record is one they never saw.
  double truth_factor = 1.0;
  ActuatorFitOptions method;  ///< loss, segments, max_step, weak_threshold
  bool design = false;        ///< design the bench test first (raisc design-bench), then generate it
  BenchDesignOptions design_options;
  void describe(FieldRegistry& r);
  std::string validate() const;
  /// The fit's start and fixed values for the stage's (nominal) actuator.
  ActuatorFitOptions fit_options(const ActuatorParams& nominal) const;
};

/// Expected standard errors by parameter name (from a design).
using ExpectedErrors = std::vector<std::pair<std::string, double>>;

struct FittedActuator {
  std::string source;        ///< what was fitted, for the YAML header
  std::size_t samples = 0;
  std::string force_source;
  ActuatorFitResult result;
  std::optional<ActuatorParams> truth;
  ExpectedErrors expected;  ///< empty without a design
};

FittedActuator fit_actuator_record(const BenchRecord& record, const ActuatorFitOptions& o, const std::string& source,
                                   std::optional<ActuatorParams> truth = std::nullopt, ExpectedErrors expected = {});

struct FitFiles {
  std::string report, actuator, outliers;  ///< "" = not written
};

/// A design as YAML (bench:, expected:, limits:), and read back: the bench
/// keys through describe_bench, the expected errors by name. Throws
/// ConfigError with file:line:column.
std::string design_text(const BenchDesign& d, const BenchLimits& limits);
struct DesignFile {
  SyntheticBenchOptions bench;
  ExpectedErrors expected;
};
DesignFile read_design_file(const std::string& path);
/// The design's summary lines for the terminal.
std::string design_summary(const BenchDesign& d);

void add_fit_files(AtomicFileSet& files, const FitFiles& paths, const FittedActuator& f);

/// `actuator:` with every key of `a`, as YAML (a --config fragment).
std::string actuator_section_text(const ActuatorParams& a);

/// The YAML header lines (status, cost, residual, each parameter).
std::string fit_summary(const FittedActuator& f);

}  // namespace raisc
