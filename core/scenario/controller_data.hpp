#pragma once
// The files a controller design reads (controller_registry.hpp
// ControllerKind::reads_files; RAISC: controller.classifier, the road
// classifier model, and controller.database, the hosm gain sets), read here
// in the scenario layer so that no controller opens a file.
#include <memory>
#include <optional>

#include "core/classify/road_classifier.hpp"
#include "core/control/controller_registry.hpp"

namespace raisc {

struct LoadedControllerData {
  std::optional<ClassifierModel> classifier;
  std::optional<ControllerDatabase> database;
  ControllerData view() const;
};

/// Reads what cfg's design needs (nothing for most). Throws ConfigError.
LoadedControllerData load_controller_data(const ControllerConfig& cfg);

/// load_controller_data, then make_controller.
std::unique_ptr<Controller> make_scenario_controller(const ControllerConfig& cfg, const DesignModel& model);

}  // namespace raisc
