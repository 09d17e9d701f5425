#include "studies/cli/scenario_options.hpp"

#include <iostream>

#include "core/scenario/controller_database.hpp"
#include "core/config/value_rules.hpp"
#include "core/road/iso8608.hpp"

namespace raisc::cli {

void ScenarioOptions::add_to(CLI::App& cmd, unsigned shortcuts) {
  cmd.add_option("--config", config_file, "YAML configuration file (sections vehicle, actuator, road, "
                                          "simulation, controller, sensor, limits; see 'raisc keys')");
  cmd.add_option("--set", sets, "override one key, dotted.path=value (repeatable), e.g. "
                                "--set vehicle.sprung_mass=350");
  if (shortcuts & kRoad) cmd.add_option("--road", road, "ISO 8608 road class A..H (sets road.type=iso, road.class)");
  if (shortcuts & kSpeed) cmd.add_option("--speed", speed_kmh, "vehicle speed [km/h] (road.speed_kmh, default 40)");
  if (shortcuts & kDuration)
    cmd.add_option("--duration", duration,
                   "simulated time [s] (simulation.duration, default " + (duration ? rules::fmt(*duration) : std::string("10")) + ")");
  if (shortcuts & kSeed)
    cmd.add_option("--seed", seed, "run seed; road and sensor seeds derive from it (simulation.seed)")->type_name("UINT");
  if (shortcuts & kController) {
    cmd.add_option("--controller", controller, "controller design (controller.type): " + joined(controller_types()));
  }
  if (shortcuts & kGains)
    cmd.add_option("--gains", gains,
                   "controller database FILE[:SET] (e.g. studies/gains/paper_table2.yaml:B); without :SET the "
                   "set named after the road class");
}

ScenarioConfig ScenarioOptions::resolve(ConfigSources& src) const {
  ScenarioConfig cfg;
  // The controller type decides which controller keys a file may carry, so
  // it is known before the file is read.
  if (!controller.empty()) apply_value("controller.type", YAML::Node(controller), {"--controller " + controller, 0, 0}, cfg, src);
  if (!config_file.empty()) {
    load_yaml_file(config_file, cfg, src);
    if (!src.weak_actuator_parameters.empty()) {
      std::string names;
      for (const auto& w : src.weak_actuator_parameters) names += (names.empty() ? "" : ", ") + w;
      std::cerr << "raisc: note: " << src.weak_mark.str() << ": weak: " << names
                << ": the fit that wrote this actuator did not determine these; their values are its start\n";
    }
  }
  if (!controller.empty()) apply_value("controller.type", YAML::Node(controller), {"--controller " + controller, 0, 0}, cfg, src);
  if (!road.empty()) {
    if (!is_iso8608_class(road))
      throw ConfigError(RoadClass::rule("--road " + road));
    apply_value("road.type", YAML::Node("iso"), {"--road " + road, 0, 0}, cfg, src);
    apply_value("road.class", YAML::Node(road), {"--road " + road, 0, 0}, cfg, src);
  }
  if (!gains.empty()) {
    const auto colon = gains.rfind(':');
    const std::string file = colon == std::string::npos ? gains : gains.substr(0, colon);
    const std::string set = colon == std::string::npos ? "" : gains.substr(colon + 1);
    const ControllerDatabase db = read_controller_database(file);
    if (!controller.empty() && controller != db.controller)
      throw ConfigError("--gains " + gains + ": the gains are for controller " + db.controller +
                        ", but --controller " + controller + " was given");
    // The set may be chosen by the road class, so the road shortcut applies first.
    RoadConfig road = cfg.road;
    if (!this->road.empty()) {
      road.type = "iso";
      road.road_class = this->road;
    }
    apply_gain_set(db, choose_gain_set(db, set, road), cfg, src);
  }
  if (speed_kmh) apply_value("road.speed_kmh", YAML::Node(*speed_kmh), {"--speed", 0, 0}, cfg, src);
  if (duration) apply_value("simulation.duration", YAML::Node(*duration), {"--duration", 0, 0}, cfg, src);
  if (seed) apply_value("simulation.seed", YAML::Node(*seed), {"--seed " + shown_value(*seed), 0, 0}, cfg, src);
  for (const auto& s : sets) apply_assignment(s, cfg, src);
  check_valid(cfg, src);
  return cfg;
}

}  // namespace raisc::cli
