#include "core/control/raisc_controller.hpp"

#include "core/config/config_error.hpp"
#include <algorithm>

namespace raisc {

void RaiscParams::describe(FieldRegistry& r, const std::string& p) {
  r.text(p + "database", database, "controller database with a hosm gain set per road class (raisc tune)");
  r.text(p + "classifier", classifier, "road classifier model (raisc train-classifier)");
  r.text(p + "default_set", default_set, "gain set used until the classifier's first output");
}

std::string RaiscParams::validate() const {
  if (database.empty()) return "controller.database: must name a controller database file (hosm sets A, B, C)";
  if (classifier.empty()) return "controller.classifier: must name a road classifier model file";
  return {};
}

RaiscController::RaiscController(const RaiscParams& p, const HosmParams& hosm, const VehicleParams& v,
                                 const ActuatorParams& a, const ClassifierModel& model, const ControllerDatabase& db)
    : model_(model) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  if (db.controller != "hosm")
    throw ConfigError(p.database + ": RAISC switches HOSM-NSTSM gains, but the database holds " + db.controller + " gains");
  const auto ranges = HosmParams::gain_ranges();
  for (const auto& cls : model_.class_names) {
    const GainSet* g = db.find(cls);
    if (!g)
      throw ConfigError(p.database + ": no gain set for class " + cls + " that the classifier names (sets: " +
                        db.set_names() + ")");
    // Each gain through the law's own keys (the one list of its gains).
    HosmParams h = hosm;
    FieldRegistry keys;
    h.describe(keys, "");
    for (const auto& [k, val] : g->gains) {
      const bool tuned = std::any_of(ranges.begin(), ranges.end(), [&](const GainRange& r) { return r.key == k; });
      if (!tuned) throw ConfigError(p.database + ": set " + cls + ": '" + k + "' is not a HOSM-NSTSM gain");
      keys.find(k)->set(YAML::Node(val));
    }
    laws_.push_back(std::make_unique<HosmNstsmController>(h, v, a));
  }
  default_ = -1;
  for (std::size_t i = 0; i < model_.class_names.size(); ++i)
    if (model_.class_names[i] == p.default_set) default_ = static_cast<int>(i);
  if (default_ < 0) throw ConfigError("controller.default_set = " + p.default_set + ": not a class of the classifier");
}

void RaiscController::reset(ControllerState& s) const {
  s = ControllerState{};
  s.mode = default_;
}

double RaiscController::command(const Measurement& m, double dt, ControllerState& s) const {
  if (!s.ext) s.ext = std::make_shared<OnlineClassifier>(model_, 1.0 / dt);
  auto& online = *static_cast<OnlineClassifier*>(s.ext.get());
  if (online.push(model_.signal == "wheel_acc" ? m.wheel_acc : m.body_acc) && online.current_class() >= 0)
    s.mode = online.current_class();
  // The law of the current set; integrals v[0], v[1] are shared by every set.
  return laws_[static_cast<std::size_t>(s.mode)]->command(m, dt, s);
}

}  // namespace raisc
