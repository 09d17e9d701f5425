#include "core/config/allowed_keys.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/config/field_registry.hpp"

namespace raisc {

void check_allowed_keys(const YAML::Node& map, const std::string& file, const std::string& where,
                        const std::vector<std::string>& allowed) {
  auto at = [&](const YAML::Node& n) { return SourceMark{file, n.Mark().line + 1, n.Mark().column + 1}.str(); };
  if (!map.IsMap()) throw ConfigError(at(map) + ": " + where + ": expected a mapping");
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) throw ConfigError(at(kv.first) + ": " + where + ": keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string best;
    std::size_t bd = 99;
    for (const auto& a : allowed)
      if (edit_distance(k, a) < bd) bd = edit_distance(k, a), best = a;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError(at(kv.first) + ": unknown key " + shown_value(where + k) +
                      (bd <= 3 ? " (did you mean '" + where + best + "'?)" : " (allowed: " + list + ")"));
  }
}

}  // namespace raisc
