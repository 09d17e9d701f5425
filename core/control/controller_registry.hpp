#pragma once
// The controller designs by name: the one list `controller.type` accepts,
// `raisc keys` prints and every front end offers. Each entry says which
// keys the design has (under `controller.`), its rules, its tuned gains
// with their ranges, the measurement channels it reads and how it is
// built. A new design is one entry in controller_registry.cpp plus its own
// params struct and controller class (docs/architecture.md).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/classify/road_classifier.hpp"
#include "core/control/controller_config.hpp"
#include "core/control/gain_set.hpp"

namespace raisc {

/// What a design reads from files (RAISC: the classifier model and the
/// controller database); loaded by the scenario layer, never by a controller.
struct ControllerData {
  const ClassifierModel* classifier = nullptr;
  const ControllerDatabase* database = nullptr;
};

struct ControllerKind {
  std::string name;
  std::string doc;  ///< one line, with the paper's equations
  std::function<void(ControllerConfig&, FieldRegistry&, const std::string& prefix)> describe;
  std::function<std::string(const ControllerConfig&)> validate;
  std::function<std::vector<GainRange>()> gain_ranges;  ///< tuned gains; empty: nothing to tune
  std::function<std::vector<double>(const ControllerConfig&)> gains;
  /// Writes tuned gains (gain_ranges()' order) into the typed parameters.
  std::function<void(ControllerConfig&, const std::vector<double>&)> set_gains;
  std::function<std::vector<std::string>(const ControllerConfig&)> needs;  ///< Measurement channels
  std::function<std::unique_ptr<Controller>(const ControllerConfig&, const DesignModel&, const ControllerData&)> make;
  bool reads_files = false;  ///< needs ControllerData (controller.database, controller.classifier)
  /// A design of the whole half or full car (car_lqr): built once on the
  /// vehicle and run at every corner; else each axle's corners get a design
  /// on their quarter car.
  bool whole_car = false;
  /// The design feeds the road ahead forward when the run has a preview
  /// (`preview:`, DesignModel::preview_points); the others refuse one.
  bool preview = false;
};

/// Every design, in the order `raisc keys` lists them.
const std::vector<ControllerKind>& controller_kinds();
/// The designs with tuned gains (what `tune` accepts).
std::vector<std::string> tuned_controller_types();
/// The design named `name`, nullptr if none.
const ControllerKind* find_controller_kind(const std::string& name);
/// The design named `name`; throws ConfigError naming the designs.
const ControllerKind& controller_kind(const std::string& name);

}  // namespace raisc
