#include "core/control/raisc_controller.hpp"

#include "core/config/config_error.hpp"
#include <algorithm>

namespace raisc {

void RaiscParams::describe(FieldRegistry& r, const std::string& p) {
  r.text(p + "database", database, "controller database with a hosm gain set per road class (raisc tune)");
  r.text(p + "classifier", classifier, "road classifier model (raisc train-classifier)");
  r.text(p + "default_set", default_set, "gain set used until the classifier's first output");
  r.flag(p + "axle_preview", axle_preview,
         "half and full car: the rear corners switch to the set the front named, a wheelbase later");
}

std::string RaiscParams::validate() const {
  if (database.empty()) return "controller.database: must name a controller database file (hosm sets A, B, C)";
  if (classifier.empty()) return "controller.classifier: must name a road classifier model file";
  return {};
}

RaiscController::RaiscController(const RaiscParams& p, const HosmParams& hosm, const VehicleParams& v,
                                 const ActuatorParams& a, const ClassifierModel& model, const ControllerDatabase& db,
                                 double speed)
    : model_(model), speed_(speed), axle_preview_(p.axle_preview) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  if (db.controller != "hosm")
    throw ConfigError(p.database + ": RAISC switches HOSM-NSTSM gains, but the database holds " + db.controller + " gains");
  const auto ranges = HosmParams::gain_ranges();
  std::vector<std::string> law_set;  // the set of each law
  auto add_law = [&](const std::string& cls) {
    const GainSet* g = db.find(cls);
    // Each gain through the law's own keys (the one list of its gains).
    HosmParams h = hosm;
    FieldRegistry keys;
    h.describe(keys, "");
    for (const auto& [k, val] : g->gains) {
      const std::string& key = k;  // (a structured binding is not captured by clang < 16)
      const bool tuned = std::any_of(ranges.begin(), ranges.end(), [&](const GainRange& r) { return r.key == key; });
      if (!tuned) throw ConfigError(p.database + ": set " + cls + ": '" + k + "' is not a HOSM-NSTSM gain");
      keys.find(k)->set(YAML::Node(val));
    }
    laws_.push_back(hosm_coeffs(h, v, a));
    law_set.push_back(cls);
    return static_cast<int>(laws_.size()) - 1;
  };
  const bool nearest = model_.method == "iso_psd";
  std::vector<int> with_set;  // class indices that have a set
  for (std::size_t k = 0; k < model_.class_names.size(); ++k) {
    const std::string& cls = model_.class_names[k];
    if (db.find(cls)) {
      with_set.push_back(static_cast<int>(k));
      law_of_.push_back(add_law(cls));
    } else if (!nearest) {
      throw ConfigError(p.database + ": no gain set for class " + cls + " that the classifier names (sets: " +
                        db.set_names() + ")");
    } else {
      law_of_.push_back(-1);
    }
  }
  if (with_set.empty())
    throw ConfigError(p.database + ": no gain set for any class the classifier names (sets: " + db.set_names() + ")");
  for (std::size_t k = 0; k < law_of_.size(); ++k) {
    if (law_of_[k] >= 0) continue;
    int best = with_set.front();
    for (int c : with_set)
      if (std::abs(c - static_cast<int>(k)) <= std::abs(best - static_cast<int>(k))) best = c;
    law_of_[k] = law_of_[static_cast<std::size_t>(best)];
  }
  default_ = -1;
  for (std::size_t i = 0; i < law_set.size(); ++i)
    if (law_set[i] == p.default_set) default_ = static_cast<int>(i);
  if (default_ < 0)
    throw ConfigError("controller.default_set = " + p.default_set + ": not a class of the classifier with a gain set");
}

}  // namespace raisc
