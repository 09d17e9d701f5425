#include "studies/cli/option_flags.hpp"

#include <sstream>

#include "core/config/config_error.hpp"

namespace raisc::cli {

namespace {

std::string default_text(const Field& f) {
  const YAML::Node v = f.get();
  if (v.IsSequence()) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x.Scalar();
    return s;
  }
  return v.IsScalar() ? v.Scalar() : "";
}

}  // namespace

std::shared_ptr<OptionFlags> OptionFlags::add(CLI::App& cmd, FieldRegistry reg, std::function<std::string()> validate) {
  auto f = std::shared_ptr<OptionFlags>(new OptionFlags());
  f->reg_ = std::move(reg);
  f->validate_ = std::move(validate);
  for (const auto& field : f->reg_.fields()) {
    const std::string flag = cli_flag(field);
    std::string help = field.doc;
    if (!field.unit.empty() && field.unit != "-") help += " [" + field.unit + "]";
    if (field.type == "list") help += ", comma-separated";
    help += " (default " + default_text(field) + "; key " + field.path + ")";
    const std::string type = field.type == "number" ? "FLOAT" : field.type == "integer" ? "INT" : field.type == "seed" ? "UINT"
                             : field.type == "list" ? "LIST" : field.type == "flag" ? "BOOL" : "TEXT";
    f->options_[flag] = cmd.add_option(flag, f->given_[flag], help)->type_name(type);
  }
  return f;
}

void OptionFlags::apply() const {
  // Accepted or refused on the final values (a rule between two keys, e.g.
  // chirp_high < sample_rate / 2, must not depend on the flags' order); a
  // refusal is then replayed flag by flag from the values before, so the
  // message names the flag that broke the rule.
  std::vector<std::pair<const Field*, YAML::Node>> before;
  for (const auto& field : reg_.fields())
    if (options_.at(cli_flag(field))->count() != 0) before.emplace_back(&field, YAML::Clone(field.get()));
  auto set_all = [&](bool check_each) {
    for (const auto& field : reg_.fields()) {
      const std::string flag = cli_flag(field);
      if (options_.at(flag)->count() == 0) continue;
      const std::string& text = given_.at(flag);
      YAML::Node v;
      if (field.type == "list") {
        v = YAML::Node(YAML::NodeType::Sequence);
        std::stringstream ss(text);
        for (std::string item; std::getline(ss, item, ',');) v.push_back(item);
      } else {
        v = YAML::Node(text);
      }
      try {
        field.set(v);
      } catch (const ConfigError& e) {
        throw ConfigError(flag + " " + text + ": " + e.what());
      }
      if (check_each)
        if (auto e = validate_(); !e.empty()) throw ConfigError(flag + " " + text + ": " + e);
    }
  };
  set_all(false);
  if (validate_().empty()) return;
  for (const auto& [f, v] : before) f->set(v);
  set_all(true);
  if (auto e = validate_(); !e.empty()) throw ConfigError(e);
}

}  // namespace raisc::cli
