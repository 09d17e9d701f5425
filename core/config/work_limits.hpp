#pragma once
// The limits on every count and size a user can give (docs/hardening.md).
// Each is checked where the value is loaded (a flag, a config key, a study
// stage, a model file), so that no accepted input makes raisc allocate
// without bound or run for days; the message names the value, the limit
// and what the value would have cost. `raisc limits` prints this table.
#include <cstddef>
#include <string>
#include <vector>

namespace raisc {

inline constexpr int kMaxThreads = 1024;                       ///< OpenMP threads of any command
inline constexpr std::size_t kMaxYamlBytes = 16u << 20;        ///< a configuration, study, database or model file
inline constexpr int kMaxYamlDepth = 64;                       ///< nesting of YAML mappings and lists
inline constexpr std::size_t kMaxYamlNodes = 2'000'000;        ///< nodes visited, aliases expanded
inline constexpr std::size_t kMaxCsvBytes = 1u << 30;          ///< a CSV input (profile, bench record, signal)
inline constexpr std::size_t kMaxStageCases = 1'000'000;       ///< grid x zip x random x replicates of a stage
inline constexpr double kMaxStepsPerRun = 1e9;                 ///< simulation.duration / simulation.dt
inline constexpr double kMaxTraceRows = 5e6;                   ///< rows of one trace (duration / dt / decimation)
inline constexpr int kMaxSwarm = 10'000;                       ///< PSO particles
inline constexpr int kMaxIterations = 100'000;                 ///< PSO iterations
inline constexpr double kMaxTuneRuns = 1e8;                    ///< closed-loop runs of one tuning (evaluations x realisations)
inline constexpr int kMaxRealisations = 10'000;                ///< road realisations of a tuning or a held-out check
inline constexpr double kMaxBenchSamples = 1e7;                ///< samples of a synthetic bench record
inline constexpr double kMaxFitSubsteps = 2e8;                 ///< RK4 sub-steps of the actuator fit's model over one record
inline constexpr double kMaxDesignSamples = 1e6;               ///< the sample budget of a bench test design (max_samples)
inline constexpr double kMaxClassifierSeconds = 1e5;           ///< simulated seconds of one classifier data set
inline constexpr double kMaxPreviewPoints = 1e5;               ///< points of a preview buffer (horizon / control period)

/// "" when threads lies in [0, kMaxThreads], else "--threads = n: must lie in
/// [0, 1024] (0: all cores)" (for every options struct with a thread count).
std::string threads_rule(int threads);

/// One row of `raisc limits`.
struct WorkLimit {
  std::string name;     ///< what is limited
  double value;         ///< the limit
  std::string applies;  ///< the flags and keys it applies to
  std::string cost;     ///< what one unit costs, so a user can size a run
};

/// Every limit above, in the order of this header.
const std::vector<WorkLimit>& work_limits();

/// "<what> = <value>: must be <= <limit> (<cost of value>)", or "" when
/// value <= limit (for validate() functions that return their rule).
std::string work_limit_message(const std::string& what, double value, double limit, double unit_bytes = 0,
                               double unit_seconds = 0);

/// Throws ConfigError "<what> = <value>: must be <= <limit> (<cost of value>)"
/// when value > limit. `unit_cost` says what one unit costs, e.g.
/// "200 bytes of table per case"; it is multiplied out in the message.
void check_work_limit(const std::string& what, double value, double limit, double unit_bytes = 0,
                      double unit_seconds = 0);

}  // namespace raisc
