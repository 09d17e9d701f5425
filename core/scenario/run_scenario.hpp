#pragma once
// One closed-loop run from a ScenarioConfig: builds the plant, the road (its
// seed derived from simulation.seed), the controller (designed on the
// nominal model unless a design model is given) and runs the simulator.
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>

#include "core/scenario/scenario_config.hpp"
#include "core/scenario/closed_loop.hpp"

namespace raisc {

struct ScenarioRun {
  SimResult result;
  std::uint64_t road_seed = 0;
  std::uint64_t sensor_seed = 0;
};

/// Seeds used by a run with run seed `seed`.
std::uint64_t road_seed_of(std::uint64_t seed);
std::uint64_t sensor_seed_of(std::uint64_t seed);

/// One run made ready: the plant, road and controller it owns and the setup
/// that points at them (not copyable: the setup holds their addresses).
struct PreparedRun {
  std::unique_ptr<QuarterCar> plant;        ///< layout quarter
  std::unique_ptr<CarModel<2>> half_car;    ///< layout half
  std::unique_ptr<CarModel<4>> full_car;    ///< layout full
  std::shared_ptr<const RoadSignal> road;   ///< the (left) track
  std::shared_ptr<const RoadSignal> right_road;  ///< a full car's independent right track
  std::unique_ptr<Controller> controller;   ///< the quarter car's, or the front corners'
  std::unique_ptr<Controller> rear_controller;  ///< a half or full car's rear corners'
  SimulationSetup setup;
  ScenarioRun run;  ///< the seeds; result filled by the simulator
  PreparedRun() = default;
  PreparedRun(const PreparedRun&) = delete;
  PreparedRun& operator=(const PreparedRun&) = delete;
};

/// The road of a run of `cfg` with run seed cfg.simulation.seed (make_road
/// with the derived road seed): what prepare_run builds when no road is
/// given. A half or full car's covers the run plus the front axle's lead; a
/// run with preview, the preview's reach too (PreviewParams::reach).
std::shared_ptr<const RoadSignal> scenario_road(const ScenarioConfig& cfg);
/// How far ahead of the rear wheels the front wheels run [s] (0 for the
/// quarter car): the road must cover the duration and this.
double road_lead(const ScenarioConfig& cfg);

/// Builds what run_scenario runs. `road`, when given, must be
/// scenario_road(cfg) (a road shared by runs on the same realisation: built
/// once, read by many). Throws ConfigError for an invalid configuration.
std::unique_ptr<PreparedRun> prepare_run(const ScenarioConfig& cfg, const std::optional<DesignModel>& design = std::nullopt,
                                         std::shared_ptr<const RoadSignal> road = nullptr);

/// Runs prepared runs in simulator lanes (closed_loop.hpp): each result
/// is the one run_scenario gives, bit for bit. Fills each run's result.
void run_prepared(std::vector<std::unique_ptr<PreparedRun>>& runs);

/// Throws ConfigError for an invalid configuration. `observer`, when given,
/// sees every plant step (SimulationSetup::on_step).
ScenarioRun run_scenario(const ScenarioConfig& cfg, Trace* trace = nullptr,
                         const std::optional<DesignModel>& design = std::nullopt, const StepObserver& observer = {});

/// The label of the road in CSV rows: the class, the sequence ("A-B-C") or
/// "profile".
std::string road_label(const RoadConfig& road);

/// Metric CSV columns (header line without newline) and one row.
std::string metrics_csv_header(VehicleLayout l = VehicleLayout::quarter);
std::string metrics_csv_row(const ScenarioConfig& cfg, const ScenarioRun& run);

}  // namespace raisc
