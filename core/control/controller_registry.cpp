#include "core/control/controller_registry.hpp"

#include "core/control/car_lqr.hpp"

#include "core/config/config_error.hpp"
#include "core/control/fixed_command.hpp"
#include "core/control/preview_lqr.hpp"

namespace raisc {

namespace {

/// An entry for a design whose parameters are one struct P of
/// ControllerConfig (member `m`) with describe/validate/gain_ranges/gains.
template <class P, class Make>
ControllerKind tuned_design(const std::string& name, const std::string& doc, P ControllerConfig::*m, Make make,
                            std::vector<std::string> needs) {
  ControllerKind k;
  k.name = name;
  k.doc = doc;
  k.describe = [m](ControllerConfig& c, FieldRegistry& r, const std::string& p) { (c.*m).describe(r, p); };
  k.validate = [m](const ControllerConfig& c) { return (c.*m).validate(); };
  k.gain_ranges = [] { return P::gain_ranges(); };
  k.gains = [m](const ControllerConfig& c) { return (c.*m).gains(); };
  k.set_gains = [m](ControllerConfig& c, const std::vector<double>& x) { (c.*m).set_gains(x); };
  k.needs = [needs](const ControllerConfig&) { return needs; };
  k.make = [m, make](const ControllerConfig& c, const DesignModel& d, const ControllerData&) -> std::unique_ptr<Controller> {
    return make(c.*m, d);
  };
  return k;
}

std::vector<ControllerKind> build() {
  std::vector<ControllerKind> v;
  const auto nothing = [] { return std::vector<GainRange>{}; };
  const auto no_gains = [](const ControllerConfig&) { return std::vector<double>{}; };
  const auto set_none = [](ControllerConfig&, const std::vector<double>&) {};
  {
    ControllerKind k;
    k.name = "passive";
    k.doc = "no actuator force: the passive car (spring, damper, tyre)";
    k.describe = [](ControllerConfig&, FieldRegistry&, const std::string&) {};
    k.validate = [](const ControllerConfig&) { return std::string(); };
    k.gain_ranges = nothing;
    k.gains = no_gains;
    k.set_gains = set_none;
    k.needs = [](const ControllerConfig&) { return std::vector<std::string>{}; };
    k.make = [](const ControllerConfig&, const DesignModel&, const ControllerData&) -> std::unique_ptr<Controller> {
      return make_passive_controller();
    };
    v.push_back(k);
  }
  {
    ControllerKind k;
    k.name = "constant";
    k.doc = "a fixed valve opening U for the whole run (actuator tests)";
    k.describe = [](ControllerConfig& c, FieldRegistry& r, const std::string& p) { c.constant.describe(r, p); };
    k.validate = [](const ControllerConfig& c) { return c.constant.validate(); };
    k.gain_ranges = nothing;
    k.gains = no_gains;
    k.set_gains = set_none;
    k.needs = [](const ControllerConfig&) { return std::vector<std::string>{}; };
    k.make = [](const ControllerConfig& c, const DesignModel&, const ControllerData&) -> std::unique_ptr<Controller> {
      return make_constant_controller(c.constant.valve_command);
    };
    v.push_back(k);
  }
  // Every active design closes the inner force loop on stroke rate and force.
  {
    ControllerKind k = tuned_design(
        "hosm", "HOSM-NSTSM: recursive non-singular terminal sliding mode with super-twisting (eqs 10-22)",
        &ControllerConfig::hosm,
        [](const HosmParams& p, const DesignModel& d) { return make_hosm_controller(p, d.vehicle, d.actuator); },
        {});
    k.needs = [](const ControllerConfig& c) {
      std::vector<std::string> n = {"stroke", "stroke_rate", "force"};
      if (c.hosm.use_tire_deflection) n.push_back("tire_deflection");
      return n;
    };
    v.push_back(k);
  }
  v.push_back(tuned_design(
      "ihosm", "I-HOSM baseline: backstepping with an integral higher-order sliding mode (docs/controllers.md)", &ControllerConfig::ihosm,
      [](const IhosmParams& p, const DesignModel& d) { return make_ihosm_controller(p, d.vehicle, d.actuator); },
      {"stroke", "stroke_rate", "body_vel", "force"}));
  v.push_back(tuned_design(
      "ann", "ANN baseline: a feed-forward network whose weights are tuned like gains", &ControllerConfig::ann,
      [](const AnnParams& p, const DesignModel& d) { return make_ann_controller(p, d.actuator); },
      {"stroke", "stroke_rate", "body_vel", "wheel_vel", "force"}));
  v.push_back(tuned_design(
      "skyhook", "skyhook (Karnopp): F_d = -c_sky xb' - c_ground xw' through the force loop", &ControllerConfig::skyhook,
      [](const SkyhookParams& p, const DesignModel& d) { return make_skyhook_controller(p, d.actuator); },
      {"stroke_rate", "body_vel", "wheel_vel", "force"}));
  v.push_back(tuned_design(
      "lqr", "LQR full-state feedback on the linearised quarter car (ideal force actuator)", &ControllerConfig::lqr,
      [](const LqrParams& p, const DesignModel& d) {
        return d.preview_points > 0 ? make_preview_lqr_controller(p, d.vehicle, d.actuator, d.preview_points, d.preview_lead,
                                                                      d.control_period)
                                    : make_lqr_controller(p, d.vehicle, d.actuator);
      },
      {"stroke", "stroke_rate", "body_vel", "wheel_vel", "tire_deflection", "force"}));
  v.back().preview = true;
  v.push_back(tuned_design(
      "car_lqr", "whole-vehicle LQR of the half or full car: every corner's force from the whole car's state (lqr's weights)",
      &ControllerConfig::lqr,
      [](const LqrParams& p, const DesignModel& d) { return make_car_lqr_controller(p, d.vehicle, d.actuator); },
      {"stroke", "stroke_rate", "body_vel", "wheel_vel", "tire_deflection", "force"}));
  v.back().whole_car = true;
  {
    ControllerKind k;
    k.name = "raisc";
    k.doc = "RAISC online: HOSM-NSTSM whose gain set the road classifier picks (Sect 3.4)";
    k.describe = [](ControllerConfig& c, FieldRegistry& r, const std::string& p) {
      c.raisc.describe(r, p);
      c.hosm.describe(r, p);
    };
    k.validate = [](const ControllerConfig& c) {
      if (auto e = c.raisc.validate(); !e.empty()) return e;
      return c.hosm.validate();
    };
    k.gain_ranges = nothing;  // the gains come from the database
    k.gains = no_gains;
    k.set_gains = set_none;
    k.needs = [](const ControllerConfig& c) {
      std::vector<std::string> n = {"stroke", "stroke_rate", "force"};
      if (c.hosm.use_tire_deflection) n.push_back("tire_deflection");
      n.push_back("wheel_acc");  // the classifier's signal (or body_acc, per model)
      return n;
    };
    k.make = [](const ControllerConfig& c, const DesignModel& d, const ControllerData& data) -> std::unique_ptr<Controller> {
      if (!data.classifier || !data.database)
        throw ConfigError("controller.type = raisc: the classifier model and the controller database must be loaded first");
      return std::make_unique<RaiscController>(c.raisc, c.hosm, d.vehicle, d.actuator, *data.classifier, *data.database,
                                               d.speed);
    };
    k.reads_files = true;
    v.push_back(k);
  }
  v.push_back(tuned_design(
      "hybrid", "hybrid skyhook-groundhook: F_d = -G [alpha xb' - (1 - alpha) xw'] through the force loop",
      &ControllerConfig::hybrid,
      [](const HybridHookParams& p, const DesignModel& d) { return make_hybrid_hook_controller(p, d.actuator); },
      {"stroke_rate", "body_vel", "wheel_vel", "force"}));
  return v;
}

}  // namespace

const std::vector<ControllerKind>& controller_kinds() {
  static const std::vector<ControllerKind> v = build();
  return v;
}

std::vector<std::string> tuned_controller_types() {
  std::vector<std::string> v;
  for (const auto& k : controller_kinds())
    if (!k.gain_ranges().empty()) v.push_back(k.name);
  return v;
}

const ControllerKind* find_controller_kind(const std::string& name) {
  for (const auto& k : controller_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

const ControllerKind& controller_kind(const std::string& name) {
  if (const ControllerKind* k = find_controller_kind(name)) return *k;
  throw ConfigError("controller.type = " + name + ": unknown controller (one of " + joined(controller_types()) + ")");
}

}  // namespace raisc
