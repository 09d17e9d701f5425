#include "core/scenario/controller_data.hpp"

#include "core/scenario/controller_database.hpp"

namespace raisc {

ControllerData LoadedControllerData::view() const {
  return {classifier ? &*classifier : nullptr, database ? &*database : nullptr};
}

LoadedControllerData load_controller_data(const ControllerConfig& cfg) {
  LoadedControllerData d;
  const ControllerKind* k = find_controller_kind(cfg.type);
  if (!k || !k->reads_files) return d;
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  d.classifier = load_classifier(cfg.raisc.classifier);
  d.database = read_controller_database(cfg.raisc.database);
  return d;
}

std::unique_ptr<Controller> make_scenario_controller(const ControllerConfig& cfg, const DesignModel& model) {
  const LoadedControllerData d = load_controller_data(cfg);
  return make_controller(cfg, model, d.view());
}

}  // namespace raisc
