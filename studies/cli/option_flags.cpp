#include "studies/cli/option_flags.hpp"

#include <sstream>
#include <vector>

#include "core/config/config_error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/config/option_section.hpp"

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
  std::vector<GivenValue> given;
  std::vector<std::string> labels;  // "--flag text" of each given value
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
    given.push_back({&field, v});
    labels.push_back(flag + " " + text);
  }
  set_then_validate(given, validate_, [&](std::size_t i, const std::string& message) {
    throw ConfigError(i == given.size() ? message : labels[i] + ": " + message);
  });
}

void check_outputs_apart(std::initializer_list<std::pair<std::string, std::string>> outputs) {
  const std::vector<std::pair<std::string, std::string>> o(outputs);
  auto file = [](const std::string& p) { return !p.empty() && p != "-"; };
  for (std::size_t i = 0; i < o.size(); ++i)
    for (std::size_t j = 0; j < o.size(); ++j) {
      const auto& [a, pa] = o[i];
      const auto& [b, pb] = o[j];
      if (i == j || !file(pa) || !file(pb)) continue;
      if (i < j && same_output_file(pa, pb))
        throw ConfigError(a + " and " + b + " name one file (" + pa + "): two outputs of one command need two files");
      if (same_output_file(pa, pb + ".json"))
        throw ConfigError(a + " " + pa + ": is the sidecar of " + b +
                          "'s file (a table's provenance is TABLE.json): two outputs of one command on one file");
    }
}

}  // namespace raisc::cli
