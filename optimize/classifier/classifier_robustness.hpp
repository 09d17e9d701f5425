#pragma once
// The classifier off its design point (docs/classifier.md "Robustness"):
// frames right per cell of {designs} x {speeds} x {road classes}, on roads
// drawn from a seed of their own (never a training or testing road), for
// several models side by side on the same closed-loop records.
//
// A cell: one closed-loop run of `duration` under the design at the speed on
// an ISO road of the class; every output instant after the first frame is
// scored: right (the class named is the road's), wrong, or unknown (the
// model's status; counted as not right). A run that fails (diverges, a
// design that cannot be built) is a row with that status and no fractions.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/classify/road_classifier.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/scenario/scenario_config.hpp"

namespace raisc {

struct RobustnessGrid {
  /// Designs: a controller type with its default gains or TYPE:SET of the database.
  std::vector<std::string> controllers = {"passive", "skyhook", "lqr", "hosm:A", "hosm:B", "hosm:C"};
  std::vector<double> speeds = {25, 40, 55, 70};               ///< [km/h]
  std::vector<std::string> classes = {"A", "B", "C", "D", "E"};
  double duration = 20;      ///< per cell [s]
  std::uint64_t seed = 1;    ///< the cells' roads: derive_seed(seed, "robustness", cell)
  int threads = 0;
  // Not keys: where the runs go.
  const Ranks* ranks = nullptr;
  LoadReport* load = nullptr;
  std::function<void(std::size_t, std::size_t)> progress;  ///< (runs done, runs in all)

  /// First rule broken ("" if none), naming flag and (key).
  std::string validate() const;
  std::size_t cells() const { return controllers.size() * speeds.size() * classes.size(); }
};

struct RobustnessCell {
  std::string method, controller, road;
  double speed_kmh = 0;
  std::uint64_t road_seed = 0;
  std::string status = "ok";  ///< ok, or why the cell has no score
  int frames = 0, right = 0, wrong = 0, unknown = 0;
  bool constraints_ok = false;     ///< the closed-loop run met the stroke, force and S_c limits
  double max_tire_load_ratio = 0;  ///< its max S_c (> 1: the real tyre would leave the road) [-]
  double fraction_right() const { return frames > 0 ? static_cast<double>(right) / frames : 0.0; }
};

/// Every cell for every model (rows: model-major, then design, speed,
/// class). The models must share rate and frame (the record is captured
/// once per cell).
std::vector<RobustnessCell> evaluate_robustness(const ScenarioConfig& base, const ControllerDatabase& db,
                                                const std::vector<const ClassifierModel*>& models,
                                                const RobustnessGrid& g);

}  // namespace raisc
