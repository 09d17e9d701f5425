#include "core/config/field_registry.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"
#include "core/config/yaml_input.hpp"

namespace raisc {
namespace {

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return shown_value(n.Scalar());
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "nothing";
}

void require_scalar(const YAML::Node& n, const char* what) {
  if (!n.IsScalar()) throw ConfigError(std::string("expected ") + what + ", got " + scalar_text(n));
}

}  // namespace

void FieldRegistry::add(Field f) { fields_.push_back(std::move(f)); }

void FieldRegistry::number(const std::string& path, double& ref, const std::string& unit,
                           const std::string& doc) {
  add({path, "number", unit, doc,
       [&ref](const YAML::Node& n) {
         require_scalar(n, "a number");
         double v;
         try {
           v = n.as<double>();
         } catch (const YAML::Exception&) {
           throw ConfigError("expected a number, got " + scalar_text(n));
         }
         if (!std::isfinite(v)) throw ConfigError("expected a finite number, got " + scalar_text(n));
         ref = v;
       },
       [&ref] { return YAML::Node(rules::shortest(ref)); }});
}

void FieldRegistry::integer(const std::string& path, int& ref, const std::string& unit,
                            const std::string& doc) {
  add({path, "integer", unit, doc,
       [&ref](const YAML::Node& n) {
         require_scalar(n, "an integer");
         try {
           ref = n.as<int>();
         } catch (const YAML::Exception&) {
           throw ConfigError("expected an integer, got " + scalar_text(n));
         }
       },
       [&ref] { return YAML::Node(ref); }});
}

void FieldRegistry::seed(const std::string& path, std::uint64_t& ref, const std::string& doc) {
  add({path, "seed", "", doc,
       [&ref](const YAML::Node& n) {
         require_scalar(n, "a non-negative integer seed");
         if (!yaml_convert(n, ref)) throw ConfigError("expected a non-negative integer seed, got " + scalar_text(n));
       },
       [&ref] { return YAML::Node(ref); }});
}

void FieldRegistry::text(const std::string& path, std::string& ref, const std::string& doc,
                         std::vector<std::string> choices) {
  std::string d = doc;
  if (!choices.empty()) {
    d += " (one of";
    for (const auto& c : choices) d += " " + c;
    d += ")";
  }
  add({path, "text", "", d,
       [&ref, choices](const YAML::Node& n) {
         require_scalar(n, "a text value");
         const std::string v = n.Scalar();
         if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
           throw ConfigError(shown_value(v) + " is not one of " + joined(choices));
         }
         ref = v;
       },
       [&ref] { return YAML::Node(ref); }});
}

void FieldRegistry::flag(const std::string& path, bool& ref, const std::string& doc) {
  add({path, "flag", "", doc,
       [&ref](const YAML::Node& n) {
         require_scalar(n, "true or false");
         try {
           ref = n.as<bool>();
         } catch (const YAML::Exception&) {
           throw ConfigError("expected true or false, got " + scalar_text(n));
         }
       },
       [&ref] { return YAML::Node(ref); }});
}

void FieldRegistry::count(const std::string& path, long& ref, const std::string& unit, const std::string& doc) {
  add({path, "integer", unit, doc,
       [&ref](const YAML::Node& n) {
         require_scalar(n, "an integer");
         if (!yaml_convert(n, ref)) throw ConfigError("expected an integer, got " + scalar_text(n));
       },
       [&ref] { return YAML::Node(ref); }});
}

void FieldRegistry::list(const std::string& path, std::vector<std::string>& ref, const std::string& doc,
                         std::vector<std::string> choices) {
  std::string d = doc;
  if (!choices.empty()) {
    d += " (each one of";
    for (const auto& c : choices) d += " " + c;
    d += ")";
  }
  add({path, "list", "", d,
       [&ref, choices, may_be_empty = ref.empty()](const YAML::Node& n) {
         if (!n.IsSequence() || (n.size() == 0 && !may_be_empty))
           throw ConfigError("expected a non-empty list, got " + scalar_text(n));
         std::vector<std::string> v;
         for (const auto& x : n) {
           require_scalar(x, "a text value in the list");
           const std::string e = x.Scalar();
           if (!choices.empty() && std::find(choices.begin(), choices.end(), e) == choices.end()) {
             throw ConfigError(shown_value(e) + " is not one of " + joined(choices));
           }
           if (std::find(v.begin(), v.end(), e) != v.end()) throw ConfigError(shown_value(e) + " appears twice");
           v.push_back(e);
         }
         ref = v;
       },
       [&ref] {
         YAML::Node n(YAML::NodeType::Sequence);
         for (const auto& e : ref) n.push_back(e);
         return n;
       }});
}

void FieldRegistry::number_list(const std::string& path, std::vector<double>& ref, const std::string& unit,
                                const std::string& doc) {
  add({path, "list", unit, doc,
       [&ref, may_be_empty = ref.empty()](const YAML::Node& n) {
         if (!n.IsSequence() || (n.size() == 0 && !may_be_empty))
           throw ConfigError("expected a non-empty list, got " + scalar_text(n));
         std::vector<double> v;
         for (const auto& x : n) {
           require_scalar(x, "a number in the list");
           double d;
           try {
             d = x.as<double>();
           } catch (const YAML::Exception&) {
             throw ConfigError("expected a number in the list, got " + scalar_text(x));
           }
           if (!std::isfinite(d)) throw ConfigError("expected a finite number in the list, got " + scalar_text(x));
           if (std::find(v.begin(), v.end(), d) != v.end()) throw ConfigError(scalar_text(x) + " appears twice");
           v.push_back(d);
         }
         ref = v;
       },
       [&ref] {
         YAML::Node n(YAML::NodeType::Sequence);
         for (double e : ref) n.push_back(rules::shortest(e));
         return n;
       }});
}

FieldRegistry& FieldRegistry::flag_name(const std::string& cli) {
  if (!fields_.empty()) fields_.back().cli = cli;
  return *this;
}

std::string cli_flag(const Field& f) {
  if (!f.cli.empty()) return f.cli;
  std::string leaf = f.path.substr(f.path.rfind('.') + 1);
  for (auto& c : leaf)
    if (c == '_') c = '-';
  return "--" + leaf;
}

const Field* FieldRegistry::find(const std::string& path) const {
  for (const auto& f : fields_)
    if (f.path == path) return &f;
  return nullptr;
}

bool FieldRegistry::is_section(const std::string& prefix) const {
  const std::string p = prefix + ".";
  return std::any_of(fields_.begin(), fields_.end(),
                     [&](const Field& f) { return f.path.compare(0, p.size(), p) == 0; });
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // A name longer than any key is no typo of one (and would cost |a| |b|).
  if (a.size() > 256 || b.size() > 256) return std::max(a.size(), b.size());
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string FieldRegistry::nearest(const std::string& path) const {
  std::string best;
  std::size_t bd = std::string::npos;
  // Compare the last component within the same section first, then whole paths.
  for (const auto& f : fields_) {
    const std::size_t d = edit_distance(path, f.path);
    if (d < bd) {
      bd = d;
      best = f.path;
    }
  }
  const std::size_t leaf = path.size() - std::min(path.size(), path.rfind('.') + 1);
  if (bd <= std::max<std::size_t>(3, leaf / 3)) return best;
  return {};
}

}  // namespace raisc
