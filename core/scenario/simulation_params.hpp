#pragma once
// How a closed-loop run is integrated and scored (YAML section `simulation:`).
#include <cstdint>
#include <string>

namespace raisc {

struct SimulationParams {
  double duration = 10.0;        ///< simulated time [s]
  double dt = 1.0e-4;            ///< RK4 step of the plant [s]
  /// Controller sample period [s], an integer multiple of dt; the command
  /// is held between samples (zero-order hold). 5 kHz by default, a
  /// digital suspension controller's rate; the plant step is half of it.
  double control_period = 2.0e-4;
  double settle_time = 1.0;      ///< initial time excluded from metrics [s]
  std::uint64_t seed = 1;        ///< run seed: road and sensor seeds derive from it
  double initial_stroke = 0.0;   ///< x_b - x_w at t = 0 [m] (regulation tests)
  int trace_decimation = 10;     ///< keep every n-th step in a trace [-]

  long steps() const;            ///< round(duration / dt)
  long control_every() const;    ///< round(control_period / dt)
  std::string validate() const;
};

/// Constraints of the paper (end of Sect 2).
struct ConstraintLimits {
  double max_stroke = 0.08;          ///< |x_b - x_w| <= [m]
  double max_force = 1500.0;         ///< |F_a| <= [N]
  double max_tire_load_ratio = 1.0;  ///< S_c < [-]
  std::string validate() const;
};

}  // namespace raisc
