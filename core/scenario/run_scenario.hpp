#pragma once
// One closed-loop run from a ScenarioConfig: builds the plant, the road (its
// seed derived from simulation.seed), the controller (designed on the
// nominal model unless a design model is given) and runs the simulator.
#include <cstdint>
#include <optional>
#include <ostream>

#include "core/scenario/scenario_config.hpp"
#include "core/scenario/simulator.hpp"

namespace raisc {

struct ScenarioRun {
  SimResult result;
  std::uint64_t road_seed = 0;
  std::uint64_t sensor_seed = 0;
};

/// Seeds used by a run with run seed `seed`.
std::uint64_t road_seed_of(std::uint64_t seed);
std::uint64_t sensor_seed_of(std::uint64_t seed);

/// Throws ConfigError for an invalid configuration. `observer`, when given,
/// sees every plant step (SimulationSetup::on_step).
ScenarioRun run_scenario(const ScenarioConfig& cfg, Trace* trace = nullptr,
                         const std::optional<DesignModel>& design = std::nullopt, const StepObserver& observer = {});

/// The label of the road in CSV rows: the class, the sequence ("A-B-C") or
/// "profile".
std::string road_label(const RoadConfig& road);

/// Metric CSV columns (header line without newline) and one row.
std::string metrics_csv_header();
std::string metrics_csv_row(const ScenarioConfig& cfg, const ScenarioRun& run);

}  // namespace raisc
