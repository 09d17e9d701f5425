#include "core/road/iso8608.hpp"

#include <cmath>
#include <numbers>

#include "core/config/config_error.hpp"

namespace raisc {

std::optional<RoadClass> RoadClass::parse(const std::string& s) {
  if (s.size() == 1 && s[0] >= 'A' && s[0] <= 'H') return RoadClass(s[0]);
  return std::nullopt;
}

RoadClass RoadClass::of(const std::string& s) {
  if (auto c = parse(s)) return *c;
  throw ConfigError(rule("road class " + shown_value(s)));
}

std::string RoadClass::rule(const std::string& what) {
  std::string list;
  for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
  return what + ": must be one of " + list + " (ISO 8608)";
}

RoadClass RoadClass::from_index(int i) {
  if (i < 0 || i > 7) throw ConfigError("road class index " + std::to_string(i) + ": must lie in [0, 7] (A..H)");
  return RoadClass(static_cast<char>('A' + i));
}

const std::vector<std::string>& RoadClass::names() {
  static const std::vector<std::string> v = {"A", "B", "C", "D", "E", "F", "G", "H"};
  return v;
}

double RoadClass::gq0() const { return 16e-6 * std::pow(4.0, index()); }

double iso8608_gq0(char road_class) {
  const auto c = RoadClass::parse(std::string(1, road_class));
  if (!c)
    throw ConfigError(RoadClass::rule(std::string("road class '") + road_class + "'"));
  return c->gq0();
}

bool is_iso8608_class(const std::string& s) { return RoadClass::parse(s).has_value(); }

const std::vector<std::string>& iso8608_classes() { return RoadClass::names(); }

double iso8608_spatial_psd(double gq0, double n, double waviness) {
  return gq0 * std::pow(n / kIsoReferenceSpatialFrequency, -waviness);
}

std::string iso8608_classes_rule(const std::vector<std::string>& classes) {
  for (const auto& c : classes)
    if (!is_iso8608_class(c)) return RoadClass::rule(shown_value(c));
  return {};
}

double iso8608_temporal_psd(double gq0, double f, double speed, double waviness) {
  return iso8608_spatial_psd(gq0, f / speed, waviness) / speed;
}

double iso8608_velocity_intensity(double gq0, double speed) {
  const double n0 = kIsoReferenceSpatialFrequency;
  return 2.0 * std::numbers::pi * std::numbers::pi * gq0 * n0 * n0 * speed;
}

}  // namespace raisc
