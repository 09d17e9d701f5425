#pragma once
// An actuator bench record: time, valve command, piston relative velocity
// and measured force, as read from CSV or generated synthetically.
//
// CSV columns (header required; names exact):
//   time_s               sample time [s], strictly increasing
//   valve_command_m      valve spool opening U [m]
//   piston_velocity_m_s  relative piston velocity xb' - xw' [m/s]
//   force_N              measured actuator force [N]       } one of
//   load_pressure_Pa     measured load pressure P_L [Pa]   } the two
// Other columns are ignored (listed in `ignored_columns`).
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/actuator_params.hpp"

namespace raisc {

struct BenchRecord {
  std::vector<double> t, u, v, f;
  std::string force_source = "force_N";    ///< or "load_pressure_Pa" (converted with A_p)
  std::vector<std::string> ignored_columns;
};

/// Reads and checks a bench CSV; a load pressure is converted to force with
/// piston_area. Throws ConfigError naming the file, line and rule.
BenchRecord read_bench_csv(const std::string& path, double piston_area);

/// Writes a record as CSV (atomically).
void write_bench_csv(const std::string& path, const BenchRecord& r);
/// The CSV text of a record.
std::string bench_csv_text(const BenchRecord& r);

struct SyntheticBenchOptions {
  double duration = 4.0;        ///< [s]
  double sample_rate = 2000.0;  ///< [Hz]
  double command_amplitude = 3e-7;   ///< multisine valve command amplitude [m]
  double velocity_amplitude = 6e-4;  ///< multisine piston velocity amplitude [m/s]
  double noise = 0.0;           ///< force noise std as a fraction of the force range [-]
  std::uint64_t seed = 1;

  /// First rule broken (finite positive duration, rate and amplitudes, noise
  /// in [0, 1], at least 50 and at most kMaxBenchSamples samples), "" if none.
  /// Messages name the bench-data flag and, in brackets, the study key.
  std::string validate() const;
};

/// A bench test of an actuator with parameters `truth`: multisine valve
/// command and piston motion (random phases from the seed), the force from
/// simulate_actuator_force, plus Gaussian noise.
BenchRecord make_synthetic_bench(const ActuatorParams& truth, const SyntheticBenchOptions& o);

}  // namespace raisc
