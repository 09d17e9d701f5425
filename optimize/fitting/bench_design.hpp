#pragma once
// Design of an actuator bench test (raisc design-bench): the excitation of
// SyntheticBenchOptions (valve chirp band and amplitude, piston stroke and
// frequency, duration, sample rate) that maximises log det of the Fisher
// information of (log alpha, log C_tp, log Cd_w) within the bench's limits,
// i.e. D-optimal design at the nominal (prior) actuator.
//
//   I = J^T J / sigma_F^2,  J_ij = dF(t_i) / d theta_j  (theta = log alpha, log C_tp,
//       log Cd_w, F(t0)), the initial force then eliminated (Schur complement)
//   expected standard error of p_j = p_j sqrt((I^-1)_jj)  (Cramer-Rao, sigma_F the
//       load cell's noise std [N])
//
// J comes from the fit's own model (simulate_actuator_force with Ceres Jets,
// sub-steps of at most 2.5e-4 s) on the excitation sampled at the candidate's
// rate. Constraints, each g <= 0 (the PSO's feasibility rules,
// optimize/problem): chirp_low <= chirp_high; stroke 2 pi f_p <= the piston
// speed limit; duration x rate <= the sample budget; peak |F| <= max_force;
// peak |F| / A_p <= max_load_pressure. With a per-sample noise the
// information grows with the number of samples, so the budget (max_samples)
// is what makes duration against rate a choice (docs/actuator_fit.md).
#include <array>
#include <cstdint>
#include <string>

#include "core/model/actuator_params.hpp"
#include "optimize/fitting/bench_record.hpp"

namespace raisc {

struct BenchLimits {
  double max_valve_opening = 1e-4;    ///< largest valve command amplitude [m]
  double max_stroke = 0.01;           ///< largest piston amplitude [m]
  double max_piston_velocity = 0.1;   ///< [m/s]
  double max_force = 5000.0;          ///< load cell / frame [N]
  double max_load_pressure = 1.55e7;  ///< |F| / A_p, relief valve [Pa]
  double min_frequency = 0.1;         ///< drive band, chirp and piston [Hz]
  double max_frequency = 20.0;        ///< [Hz]
  double min_duration = 1.0;          ///< [s]
  double max_duration = 10.0;         ///< [s]
  double min_sample_rate = 500.0;     ///< [Hz]
  double max_sample_rate = 10000.0;   ///< [Hz]
  double max_samples = 40000.0;       ///< the acquisition's sample budget
  double force_noise = 10.0;          ///< load cell noise std [N]

  /// First rule broken ("--flag (key) = v: rule"), "" if none.
  std::string validate() const;
};

struct BenchDesignOptions {
  BenchLimits limits;
  int swarm = 24;
  int iterations = 30;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores
  std::string validate() const;
};

struct BenchDesign {
  SyntheticBenchOptions bench;  ///< the proposed test (force_noise = the limits')
  bool feasible = false;
  std::array<std::string, 3> names = {"alpha", "C_tp", "Cd_w"};
  std::array<double, 3> nominal{};            ///< the prior values designed for
  std::array<double, 3> expected_std_error{}; ///< absolute, Cramer-Rao
  double log_det_information = 0.0;           ///< of the 3 x 3 Schur complement, log units
  double peak_force = 0.0;                    ///< [N] at the nominal actuator
  double peak_load_pressure = 0.0;            ///< [Pa]
  long evaluations = 0;
  std::string status;                         ///< "ok" or why no feasible design was found
};

/// The information of one excitation (the design's objective), exposed for
/// tests: log det and the expected standard errors at `nominal`.
struct BenchInformation {
  bool ok = false;
  double log_det = 0.0;
  std::array<double, 3> expected_std_error{};
  double peak_force = 0.0;
};
BenchInformation bench_information(const ActuatorParams& nominal, const SyntheticBenchOptions& b, double force_noise);

BenchDesign design_bench(const ActuatorParams& nominal, const BenchDesignOptions& o);

}  // namespace raisc
