#pragma once
// simulate: closed-loop runs and what is made of one run beside its metrics
// (its trace, the Welch PSD of its body acceleration after the settle
// time), shared by `raisc simulate` and the simulate stage kind
// (studies/runner/simulate_stage.cpp), which adds the sweep, the journal,
// eq (43) against a reference stage and the summary over replicates.
#include <optional>
#include <vector>

#include "core/scenario/run_scenario.hpp"

namespace raisc {

/// What a run reports beside its metrics.
struct SimulateExtras {
  bool trace = false;  ///< the time series at simulation.trace_decimation
  bool psd = false;    ///< the body acceleration's PSD, from the trace
  /// The trace's rate [Hz] (every round(1 / (rate dt))-th step); 0: the
  /// configuration's simulation.trace_decimation, or 400 Hz for a PSD.
  double sample_rate_hz = 0.0;
};

/// One PSD line: frequency [Hz] and density [(m/s^2)^2/Hz].
struct PsdPoint {
  double frequency_hz, density;
};

struct SimulatedRun {
  ScenarioRun run;
  Trace trace;                ///< rows when a trace or a PSD was asked for
  std::vector<PsdPoint> psd;  ///< 0 < f <= 50 Hz; empty when the run is too short (under 512 samples after the settle time)
};

/// The run of cfg (its controller designed on `design` when given), with
/// the extras asked for.
/// Throws ConfigError for an invalid configuration.
SimulatedRun simulate_run(ScenarioConfig cfg, const std::optional<DesignModel>& design, const SimulateExtras& extras);

}  // namespace raisc
