#include "core/control/controller_config.hpp"

#include <cmath>

#include "core/config/config_error.hpp"

namespace raisc {

const std::vector<std::string>& controller_types() {
  static const std::vector<std::string> t = {"passive", "constant"};
  return t;
}

void ConstantParams::describe(FieldRegistry& r, const std::string& p) {
  r.number(p + "valve_command", valve_command, "m", "fixed valve opening U (0 = closed valve)");
}

std::string ConstantParams::validate() const {
  if (!std::isfinite(valve_command)) return "controller.valve_command: must be finite";
  return {};
}

void ControllerConfig::describe(FieldRegistry& r) {
  r.text("controller.type", type, "controller design", controller_types());
  const std::string p = "controller.";
  if (type == "constant") constant.describe(r, p);
}

std::string ControllerConfig::validate() const {
  if (type == "constant") return constant.validate();
  return {};
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& cfg, const DesignModel&) {
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  if (cfg.type == "passive") return std::make_unique<PassiveController>();
  if (cfg.type == "constant") return std::make_unique<ConstantCommandController>(cfg.constant.valve_command);
  throw ConfigError("controller.type = " + cfg.type + ": unknown controller");
}

}  // namespace raisc
