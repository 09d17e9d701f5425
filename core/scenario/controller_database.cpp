#include "core/scenario/controller_database.hpp"

#include "core/control/controller_registry.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/config/allowed_keys.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/yaml_input.hpp"
#include "core/io/atomic_file.hpp"

namespace raisc {

ControllerDatabase read_controller_database(const std::string& file) {
  const YAML::Node root = load_yaml_input(file);
  if (!root.IsMap()) yaml_fail(root, file, "a controller database must be a mapping");
  check_allowed_keys(root, file, "", {"raisc", "controller", "description", "provenance", "sets"});
  if (!root["raisc"] || !root["raisc"].IsScalar() || root["raisc"].Scalar() != "controller_database")
    yaml_fail(root, file, "missing 'raisc: controller_database' (not a raisc controller database)");
  ControllerDatabase db;
  db.file = file;
  if (!root["controller"] || !root["controller"].IsScalar()) yaml_fail(root, file, "missing 'controller: <type>'");
  db.controller = root["controller"].Scalar();
  const auto& types = controller_types();
  if (std::find(types.begin(), types.end(), db.controller) == types.end())
    yaml_fail(root["controller"], file, "controller '" + db.controller + "' is not a controller type");
  if (root["description"]) db.description = yaml_as<std::string>(root["description"], file, "description", "a text");
  ScenarioConfig probe;  // the design's keys, to check each gain's name
  probe.controller.type = db.controller;
  const FieldRegistry keys = probe.registry();
  if (root["provenance"]) db.provenance = root["provenance"];
  const YAML::Node sets = root["sets"];
  if (!sets || !sets.IsMap() || sets.size() == 0) yaml_fail(root, file, "'sets' must map set names to {gains: {...}}");
  for (const auto& kv : sets) {
    GainSet g;
    g.name = kv.first.Scalar();
    if (g.name.empty() || g.name.size() > 64) yaml_fail(kv.first, file, "sets: a set name must have 1 to 64 characters");
    const YAML::Node s = kv.second;
    const std::string where = "sets." + g.name + ".";
    if (!s.IsMap() || !s["gains"] || !s["gains"].IsMap())
      yaml_fail(s, file, "sets." + g.name + ": must contain 'gains: {key: value, ...}'");
    check_allowed_keys(s, file, where, {"gains", "metrics", "provenance"});
    for (const auto& gk : s["gains"]) {
      const std::string key = gk.first.Scalar();
      const Field* f = keys.find("controller." + key);
      if (!f || f->type != "number") {
        std::string near = keys.nearest("controller." + key);
        if (near.rfind("controller.", 0) == 0) near = near.substr(11);
        yaml_fail(gk.first, file, where + "gains." + key + ": not a gain of controller " + db.controller +
                                          (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      const double v = yaml_as<double>(gk.second, file, where + "gains." + key, "a number");
      if (!std::isfinite(v)) yaml_fail(gk.second, file, where + "gains." + key + ": must be a finite number");
      g.gains.emplace_back(key, v);
      g.marks.push_back(yaml_mark(gk.second, file));
    }
    // Every tuned gain of the design, or the set would run with the
    // defaults of those it leaves out (a silent guess): refused, named.
    std::string missing;
    for (const GainRange& r : controller_kind(db.controller).gain_ranges()) {
      bool given = false;
      for (const auto& [k, v] : g.gains) given = given || k == r.key;
      if (!given) missing += (missing.empty() ? "" : ", ") + r.key;
    }
    if (!missing.empty()) {
      std::string all;
      for (const GainRange& r : controller_kind(db.controller).gain_ranges()) all += (all.empty() ? "" : ", ") + r.key;
      yaml_fail(s["gains"], file, "sets." + g.name + ".gains: " + missing + " missing (a set gives every tuned gain of controller " +
                                      db.controller + ": " + all + ")");
    }
    if (s["metrics"]) g.metrics = s["metrics"];
    if (s["provenance"]) g.provenance = s["provenance"];
    db.sets.push_back(std::move(g));
  }
  return db;
}

void write_controller_database(const std::string& file, const ControllerDatabase& db) {
  const std::string text = controller_database_text(db);
  write_file_atomically(file, [&](std::ostream& os) { os << text; });
}

std::string controller_database_text(const ControllerDatabase& db) {
  YAML::Emitter em;
  em.SetDoublePrecision(17);  // exact: the database holds the tuned gains, not a rounding of them
  em << YAML::BeginMap;
  em << YAML::Key << "raisc" << YAML::Value << "controller_database";
  em << YAML::Key << "controller" << YAML::Value << db.controller;
  if (!db.description.empty()) em << YAML::Key << "description" << YAML::Value << db.description;
  if (db.provenance && !db.provenance.IsNull()) em << YAML::Key << "provenance" << YAML::Value << db.provenance;
  em << YAML::Key << "sets" << YAML::Value << YAML::BeginMap;
  for (const auto& s : db.sets) {
    em << YAML::Key << s.name << YAML::Value << YAML::BeginMap;
    em << YAML::Key << "gains" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : s.gains) em << YAML::Key << k << YAML::Value << rules::shortest(v);
    em << YAML::EndMap;
    if (s.metrics && !s.metrics.IsNull()) em << YAML::Key << "metrics" << YAML::Value << s.metrics;
    if (s.provenance && !s.provenance.IsNull()) em << YAML::Key << "provenance" << YAML::Value << s.provenance;
    em << YAML::EndMap;
  }
  em << YAML::EndMap << YAML::EndMap;
  return std::string(em.c_str()) + "\n";
}

const GainSet& choose_gain_set(const ControllerDatabase& db, const std::string& requested, const RoadConfig& road) {
  if (!requested.empty()) {
    if (const GainSet* s = db.find(requested)) return *s;
    throw ConfigError(db.file + ": no gain set '" + requested + "' (sets: " + db.set_names() + ")");
  }
  if (road.type == "iso")
    if (const GainSet* s = db.find(road.road_class)) return *s;
  if (db.sets.size() == 1) return db.sets.front();
  throw ConfigError(db.file + ": several gain sets (" + db.set_names() +
                    ") and none named after the road class; choose one with FILE:SET");
}

void apply_gain_set(const ControllerDatabase& db, const GainSet& set, ScenarioConfig& cfg, ConfigSources& src) {
  apply_value("controller.type", YAML::Node(db.controller), SourceMark{db.file, 0, 0}, cfg, src);
  for (std::size_t i = 0; i < set.gains.size(); ++i)
    apply_value("controller." + set.gains[i].first, YAML::Node(set.gains[i].second), set.marks[i], cfg, src);
}

}  // namespace raisc
