#include "core/scenario/yaml_config.hpp"

#include "core/config/yaml_input.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace raisc {
namespace {


[[noreturn]] void fail(const SourceMark& where, const std::string& msg) {
  throw ConfigError(where.str() + ": " + msg);
}

/// Which other controller types know this key (for a clearer message).
std::string owners_of(const std::string& path) {
  std::string out;
  for (const auto& t : controller_types()) {
    ScenarioConfig probe;
    probe.controller.type = t;
    if (probe.registry().find(path)) out += (out.empty() ? "" : ", ") + t;
  }
  return out;
}

std::string unknown_key_message(const std::string& path, const ScenarioConfig& cfg,
                                const FieldRegistry& reg) {
  std::string msg = "unknown key " + shown_value(path);
  if (path.rfind("controller.", 0) == 0) {
    const std::string owners = owners_of(path);
    if (!owners.empty())
      return msg + ": not a key of controller type '" + cfg.controller.type +
             "' (it belongs to: " + owners + "; set controller.type first)";
  }
  {
    std::string layouts;
    for (const VehicleLayout l : {VehicleLayout::quarter, VehicleLayout::half, VehicleLayout::full}) {
      ScenarioConfig probe;
      probe.vehicle.layout = l;
      if (probe.registry().find(path)) layouts += std::string(layouts.empty() ? "" : ", ") + to_string(l);
    }
    if (!layouts.empty())
      return msg + ": not a key of vehicle.layout " + to_string(cfg.vehicle.layout) + " (it belongs to layout: " +
             layouts + "; set vehicle.layout first)";
  }
  if (reg.is_section(path)) {  // e.g. a stage's set: {vehicle: {sprung_mass: 300}}, which takes dotted keys
    std::string some;
    int n = 0;
    for (const auto& f : reg.fields())
      if (f.path.rfind(path + ".", 0) == 0 && n++ < 3) some += (some.empty() ? "" : ", ") + f.path;
    return msg + ": a section, not a key; here keys are dotted paths (" + some + ", ...: 'raisc keys')";
  }
  const std::string near = reg.nearest(path);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  else msg += " (run 'raisc keys' for the list of keys)";
  return msg;
}

struct Leaf {
  std::string path;
  YAML::Node node;
  SourceMark mark;
};

void collect(const YAML::Node& map, const std::string& prefix, const std::string& file,
             ScenarioConfig& cfg, const FieldRegistry& reg, std::vector<Leaf>& out) {
  for (const auto& kv : map) {
    const SourceMark km = yaml_mark(kv.first, file);
    if (!kv.first.IsScalar()) fail(km, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (reg.find(path)) {
      out.push_back({path, kv.second, yaml_mark(kv.second, file)});
    } else if (reg.is_section(path)) {
      if (!kv.second.IsMap()) fail(yaml_mark(kv.second, file), path + ": is a section, expected a mapping of keys");
      collect(kv.second, path, file, cfg, reg, out);
    } else {
      fail(km, unknown_key_message(path, cfg, reg));
    }
  }
}

}  // namespace

std::string ConfigSources::locate(const std::string& message) const {
  // The message starts with the dotted path, possibly with "[i]" and " = v".
  const auto end = message.find_first_of(" :[");
  const std::string path = message.substr(0, end);
  auto it = marks.find(path);
  if (it == marks.end()) return {};
  return it->second.str() + ": ";
}

void apply_value(const std::string& path, const YAML::Node& value, const SourceMark& where,
                 ScenarioConfig& cfg, ConfigSources& src) {
  FieldRegistry reg = cfg.registry();
  const Field* f = reg.find(path);
  if (!f) fail(where, unknown_key_message(path, cfg, reg));
  try {
    f->set(value);
  } catch (const ConfigError& e) {
    fail(where, path + ": " + e.what());
  }
  src.marks[path] = where;
}

const std::vector<std::string>& keys_applied_first() {
  static const std::vector<std::string> v = {"controller.type", "vehicle.layout"};
  return v;
}

bool applied_first(const std::string& path) {
  const auto& v = keys_applied_first();
  return std::find(v.begin(), v.end(), path) != v.end();
}

void apply_yaml(const YAML::Node& root, const std::string& file, ScenarioConfig& cfg,
                ConfigSources& src) {
  if (!root || root.IsNull()) return;
  if (!root.IsMap()) fail(yaml_mark(root, file), "the top level must be a mapping of sections");
  for (const std::string& first : keys_applied_first()) {
    const auto dot = first.find('.');
    const std::string section = first.substr(0, dot), key = first.substr(dot + 1);
    if (root[section] && root[section].IsMap() && root[section][key]) {
      const YAML::Node t = root[section][key];
      apply_value(first, t, yaml_mark(t, file), cfg, src);
    }
  }
  YAML::Node body = root;
  if (const YAML::Node weak = root["weak"]) {
    const SourceMark wm = yaml_mark(weak, file);
    if (!weak.IsSequence()) fail(wm, "weak: must be a list of actuator parameters (alpha, C_tp, Cd_w)");
    for (const auto& w : weak) {
      const std::string name = w.IsScalar() ? w.Scalar() : std::string();
      if (name != "alpha" && name != "C_tp" && name != "Cd_w")
        fail(yaml_mark(w, file), "weak: '" + name + "' is not a fitted actuator parameter (alpha, C_tp, Cd_w)");
      src.weak_actuator_parameters.push_back(name);
    }
    src.weak_mark = wm;
    body = YAML::Node(YAML::NodeType::Map);
    for (const auto& kv : root)
      if (!(kv.first.IsScalar() && kv.first.Scalar() == "weak")) body[kv.first] = kv.second;
  }
  FieldRegistry reg = cfg.registry();
  std::vector<Leaf> leaves;
  collect(body, "", file, cfg, reg, leaves);
  for (const auto& l : leaves)
    if (!applied_first(l.path)) apply_value(l.path, l.node, l.mark, cfg, src);
}

void load_yaml_file(const std::string& file, ScenarioConfig& cfg, ConfigSources& src) {
  apply_yaml(load_yaml_input(file), file, cfg, src);
}

void apply_assignment(const std::string& a, ScenarioConfig& cfg, ConfigSources& src,
                      const std::string& origin) {
  const auto eq = a.find('=');
  const SourceMark where{origin + " " + a, 0, 0};
  if (eq == std::string::npos || eq == 0)
    fail(where, "expected dotted.path=value, e.g. vehicle.sprung_mass=350");
  const std::string path = a.substr(0, eq);
  YAML::Node value;
  try {
    value = parse_yaml_text(a.substr(eq + 1), where.str());
  } catch (const ConfigError& e) {
    fail(where, path + ": value is not valid YAML (" + e.what() + ")");
  }
  apply_value(path, value, where, cfg, src);
}

void check_valid(const ScenarioConfig& cfg, const ConfigSources& src) {
  const std::string e = cfg.validate();
  if (!e.empty()) throw ConfigError(src.locate(e) + e);
}

YAML::Node resolved_yaml(ScenarioConfig& cfg) {
  YAML::Node root(YAML::NodeType::Map);
  const FieldRegistry reg = cfg.registry();
  for (const auto& f : reg.fields()) {
    std::vector<std::string> parts;
    std::stringstream ss(f.path);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    // yaml-cpp nodes are handles: create each map before walking into it.
    YAML::Node cur = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[parts[i]];
      cur.reset(next);
    }
    cur[parts.back()] = f.get();
  }
  return root;
}

}  // namespace raisc
