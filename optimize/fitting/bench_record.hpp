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
#include <functional>
#include <string>
#include <vector>

#include "core/model/actuator_params.hpp"

namespace raisc {

struct BenchRecord {
  std::vector<double> t, u, v, f;
  std::string force_source = "force_N";    ///< or "load_pressure_Pa" (converted with A_p)
  std::vector<std::string> ignored_columns;
  std::vector<std::size_t> glitch_samples;  ///< synthetic records: the samples given a spike
};

/// The fewest samples a fit takes.
inline constexpr std::size_t kMinBenchSamples = 50;

/// Names sample i of a record's column for a message: "FILE:LINE:COL:
/// NAME" of a CSV, "NAME[i]" of arrays (the Python package's).
using SamplePlace = std::function<std::string(std::size_t sample, const std::string& column)>;

/// The rules every record keeps, read from a file or given as arrays:
/// columns of one length, finite values, at most 1 % of the samples (and
/// one) at a force beyond kMaxLoadPressureFactor P_s A_p, at least
/// kMinBenchSamples samples, time strictly increasing. `measured` is the
/// force column as recorded (a load pressure before its conversion); `r.f`
/// the force [N]. Throws ConfigError at the first sample that breaks one.
void check_bench_record(const BenchRecord& r, const ActuatorParams& actuator, const std::string& source,
                        const SamplePlace& where, const std::vector<double>& measured);

/// Reads and checks a bench CSV; a load pressure is converted to force with
/// the actuator's piston area. Throws ConfigError naming the file, line,
/// column and rule, also for a record with more than 1 % of its samples (and
/// more than one) at a load pressure |F| / A_p above kMaxLoadPressureFactor
/// P_s (nothing the model can produce: a wrong unit or another actuator's
/// A_p, P_s; isolated spikes are left to the robust loss).
BenchRecord read_bench_csv(const std::string& path, const ActuatorParams& actuator);

/// The CSV text of a record.
std::string bench_csv_text(const BenchRecord& r);

struct SyntheticBenchOptions {
  double duration = 4.0;        ///< [s]
  double sample_rate = 2000.0;  ///< [Hz]
  /// Valve command: a linear chirp U(t) = A sin(2 pi (f_lo t + (f_hi - f_lo) t^2 / (2 T))).
  double command_amplitude = 2e-6;  ///< A [m]
  double chirp_low = 0.2;           ///< f_lo [Hz]
  double chirp_high = 10.0;         ///< f_hi [Hz]
  /// Piston motion x(t) = S sin(2 pi f_p t); v = x' is the record's piston
  /// velocity. (The excitation is deterministic, as a design gives it; the
  /// seed draws the noise and the glitches.)
  double stroke = 4e-4;             ///< S [m]
  double piston_frequency = 1.5;    ///< f_p [Hz]
  double noise = 0.0;           ///< force noise std as a fraction of the force range [-]
  double force_noise = 0.0;     ///< absolute force noise std [N] (added in quadrature)
  int glitches = 0;             ///< sensor spikes at random samples
  double glitch_size = 0.2;     ///< spike height as a fraction of the force range [-], sign random
  std::uint64_t seed = 1;

  /// First rule broken (finite positive duration and rate, amplitudes >= 0,
  /// 0 < f_lo <= f_hi and f_p below the Nyquist frequency, noise in [0, 1],
  /// at least 50 and at most kMaxBenchSamples samples, glitches <= samples),
  /// "" if none. Messages name the bench-data flag and, in brackets, the
  /// study key.
  std::string validate() const;
  /// Peak piston velocity 2 pi f_p S [m/s].
  double peak_velocity() const;
  /// Valve command and piston velocity at time t (the continuous excitation).
  void inputs_at(double t, double& u, double& v) const;
  /// The excitation at the record's sample times t_i = i / sample_rate,
  /// i = 0 .. round(duration x rate): t, u, v of a record, no force yet.
  BenchRecord sampled() const;
};

/// A bench test of an actuator with parameters `truth`: the chirp and the
/// piston sine above, the force from a reference solution of the force
/// equation, not the fit's integrator: Dormand-Prince 5(4) with error
/// control (Boost.Odeint, relative 1e-11, absolute 1e-8 N), the inputs as
/// continuous functions of time and the exact signed root, from F = 0 at
/// rest. Then Gaussian noise and the glitches (their samples in
/// `glitch_samples`).
BenchRecord make_synthetic_bench(const ActuatorParams& truth, const SyntheticBenchOptions& o);

}  // namespace raisc
