#include "core/control/controller_config.hpp"

#include <cmath>

#include "core/config/config_error.hpp"

namespace raisc {

const std::vector<std::string>& controller_types() {
  static const std::vector<std::string> t = {"passive", "constant", "hosm", "ihosm", "ann", "skyhook", "lqr", "raisc"};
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
  if (type == "hosm") hosm.describe(r, p);
  if (type == "ihosm") ihosm.describe(r, p);
  if (type == "ann") ann.describe(r, p);
  if (type == "skyhook") skyhook.describe(r, p);
  if (type == "lqr") lqr.describe(r, p);
  if (type == "raisc") {
    raisc.describe(r, p);
    hosm.describe(r, p);
  }
}

std::string ControllerConfig::validate() const {
  if (type == "constant") return constant.validate();
  if (type == "hosm") return hosm.validate();
  if (type == "ihosm") return ihosm.validate();
  if (type == "ann") return ann.validate();
  if (type == "skyhook") return skyhook.validate();
  if (type == "lqr") return lqr.validate();
  if (type == "raisc") {
    if (auto e = raisc.validate(); !e.empty()) return e;
    return hosm.validate();
  }
  return {};
}

std::vector<std::string> ControllerConfig::needs() const {
  // Every active design closes the inner force loop on stroke rate and force.
  if (type == "hosm" || type == "raisc") {
    std::vector<std::string> v = {"stroke", "stroke_rate", "force"};
    if (hosm.use_tire_deflection) v.push_back("tire_deflection");
    if (type == "raisc") v.push_back("wheel_acc");  // the classifier's signal (or body_acc, per model)
    return v;
  }
  if (type == "ihosm") return {"stroke", "stroke_rate", "body_vel", "force"};
  if (type == "ann") return {"stroke", "stroke_rate", "body_vel", "wheel_vel", "force"};
  if (type == "skyhook") return {"stroke_rate", "body_vel", "wheel_vel", "force"};
  if (type == "lqr") return {"stroke", "stroke_rate", "body_vel", "wheel_vel", "tire_deflection", "force"};
  return {};
}

std::vector<GainRange> ControllerConfig::gain_ranges() const {
  if (type == "hosm") return HosmParams::gain_ranges();
  if (type == "ihosm") return IhosmParams::gain_ranges();
  if (type == "ann") return AnnParams::gain_ranges();
  if (type == "skyhook") return SkyhookParams::gain_ranges();
  if (type == "lqr") return LqrParams::gain_ranges();
  return {};
}

std::vector<double> ControllerConfig::gains() const {
  if (type == "hosm") return hosm.gains();
  if (type == "ihosm") return ihosm.gains();
  if (type == "ann") return ann.gains();
  if (type == "skyhook") return skyhook.gains();
  if (type == "lqr") return lqr.gains();
  return {};
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& cfg, const DesignModel& m) {
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  if (cfg.type == "passive") return std::make_unique<PassiveController>();
  if (cfg.type == "constant") return std::make_unique<ConstantCommandController>(cfg.constant.valve_command);
  if (cfg.type == "hosm") return std::make_unique<HosmNstsmController>(cfg.hosm, m.vehicle, m.actuator);
  if (cfg.type == "ihosm") return std::make_unique<IhosmController>(cfg.ihosm, m.vehicle, m.actuator);
  if (cfg.type == "ann") return std::make_unique<AnnController>(cfg.ann, m.actuator);
  if (cfg.type == "skyhook") return std::make_unique<SkyhookController>(cfg.skyhook, m.actuator);
  if (cfg.type == "lqr") return std::make_unique<LqrController>(cfg.lqr, m.vehicle, m.actuator);
  if (cfg.type == "raisc") return std::make_unique<RaiscController>(cfg.raisc, cfg.hosm, m.vehicle, m.actuator);
  throw ConfigError("controller.type = " + cfg.type + ": unknown controller");
}

}  // namespace raisc
