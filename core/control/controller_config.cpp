#include "core/control/controller_config.hpp"

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/control/controller_registry.hpp"

namespace raisc {

const std::vector<std::string>& controller_types() {
  static const std::vector<std::string> t = [] {
    std::vector<std::string> v;
    for (const auto& k : controller_kinds()) v.push_back(k.name);
    return v;
  }();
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
  // An unknown type has no keys beyond controller.type (validate() names it).
  if (const ControllerKind* k = find_controller_kind(type)) k->describe(*this, r, "controller.");
}

std::string ControllerConfig::validate() const {
  const ControllerKind* k = find_controller_kind(type);
  return k ? k->validate(*this) : "controller.type = " + type + ": unknown controller";
}

std::vector<std::string> ControllerConfig::needs() const {
  const ControllerKind* k = find_controller_kind(type);
  return k ? k->needs(*this) : std::vector<std::string>{};
}

std::vector<GainRange> ControllerConfig::gain_ranges() const {
  const ControllerKind* k = find_controller_kind(type);
  return k ? k->gain_ranges() : std::vector<GainRange>{};
}

std::vector<double> ControllerConfig::gains() const {
  const ControllerKind* k = find_controller_kind(type);
  return k ? k->gains(*this) : std::vector<double>{};
}

void ControllerConfig::set_gains(const std::vector<double>& x) {
  const ControllerKind& k = controller_kind(type);
  const std::size_t n = k.gains(*this).size();  // (not gain_ranges(): no copy of their texts per evaluation)
  if (x.size() != n)
    throw ConfigError("controller.type = " + type + ": " + std::to_string(x.size()) + " gains given, it has " +
                      std::to_string(n));
  k.set_gains(*this, x);
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& cfg, const DesignModel& m, const ControllerData& data) {
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  return controller_kind(cfg.type).make(cfg, m, data);
}

}  // namespace raisc
