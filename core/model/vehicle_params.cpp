#include "core/model/vehicle_params.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

using rules::non_negative;
using rules::positive;

namespace {

std::string corner_rules(const std::string& axle, const CornerParams& c) {
  const std::string p = "vehicle." + axle + ".";
  for (auto e : {positive((p + "unsprung_mass").c_str(), c.unsprung_mass, "kg"),
                 positive((p + "spring_stiffness").c_str(), c.spring_stiffness, "N/m"),
                 non_negative((p + "spring_cubic").c_str(), c.spring_cubic),
                 non_negative((p + "damping").c_str(), c.damping),
                 positive((p + "tire_stiffness").c_str(), c.tire_stiffness, "N/m")})
    if (!e.empty()) return e;
  return {};
}

void describe_corner(FieldRegistry& r, const std::string& axle, CornerParams& c) {
  const std::string p = "vehicle." + axle + ".";
  const std::string of = " of each " + axle + " corner";
  r.number(p + "unsprung_mass", c.unsprung_mass, "kg", "m_w, unsprung mass" + of + " (eq 1)");
  r.number(p + "spring_stiffness", c.spring_stiffness, "N/m", "k_s, linear spring rate" + of + " (eq 2)");
  r.number(p + "spring_cubic", c.spring_cubic, "N/m^3", "k_n, cubic spring coefficient" + of + " (eq 2)");
  r.number(p + "damping", c.damping, "N s/m", "c_p, damping coefficient" + of + " (eq 1)");
  r.number(p + "tire_stiffness", c.tire_stiffness, "N/m", "k_t, tyre stiffness" + of + " (eq 1)");
}

void describe_layout(FieldRegistry& r, VehicleLayout& layout) {
  Field f;
  f.path = "vehicle.layout";
  f.type = "text";
  f.doc = "quarter: the paper's quarter car; half: bounce and pitch on two axles; full: bounce, pitch and roll on four "
          "corners (one of quarter half full)";
  f.set = [&layout](const YAML::Node& n) {
    if (!n.IsScalar()) throw ConfigError("expected a text value (quarter, half or full)");
    const auto& names = vehicle_layout_names();
    const auto it = std::find(names.begin(), names.end(), n.Scalar());
    if (it == names.end()) throw ConfigError(shown_value(n.Scalar()) + " is not one of " + joined(names));
    layout = static_cast<VehicleLayout>(it - names.begin());
  };
  f.get = [&layout] { return YAML::Node(std::string(to_string(layout))); };
  r.add(std::move(f));
}

}  // namespace

VehicleParams VehicleParams::corner_car(int i) const {
  if (layout == VehicleLayout::quarter) return *this;
  const CornerParams& c = car.corner(layout, i);
  VehicleParams q;
  q.sprung_mass = car.sprung_share(layout, i);
  q.unsprung_mass = c.unsprung_mass;
  q.tire_stiffness = c.tire_stiffness;
  q.spring_stiffness = c.spring_stiffness;
  q.spring_cubic = c.spring_cubic;
  q.damping = c.damping;
  q.gravity = gravity;
  return q;
}

std::string VehicleParams::validate() const {
  if (auto e = positive("vehicle.gravity", gravity); !e.empty()) return e;
  if (layout == VehicleLayout::quarter) {
    for (auto e : {positive("vehicle.sprung_mass", sprung_mass), positive("vehicle.unsprung_mass", unsprung_mass),
                   positive("vehicle.tire_stiffness", tire_stiffness),
                   positive("vehicle.spring_stiffness", spring_stiffness),
                   non_negative("vehicle.spring_cubic", spring_cubic), non_negative("vehicle.damping", damping)})
      if (!e.empty()) return e;
    return {};
  }
  const CarBody& b = car.body(layout);
  for (auto e : {positive("vehicle.sprung_mass", b.sprung_mass, "kg"),
                 positive("vehicle.pitch_inertia", b.pitch_inertia, "kg m^2"),
                 positive("vehicle.front_distance", b.front_distance, "m"),
                 positive("vehicle.rear_distance", b.rear_distance, "m")})
    if (!e.empty()) return e;
  if (layout == VehicleLayout::full)
    for (auto e : {positive("vehicle.roll_inertia", b.roll_inertia, "kg m^2"),
                   positive("vehicle.track_width", b.track_width, "m"),
                   non_negative("vehicle.anti_roll_front", b.anti_roll_front),
                   non_negative("vehicle.anti_roll_rear", b.anti_roll_rear)})
      if (!e.empty()) return e;
  for (auto e : {corner_rules("front", car.front), corner_rules("rear", car.rear)})
    if (!e.empty()) return e;
  return {};
}

void VehicleParams::describe(FieldRegistry& r) {
  describe_layout(r, layout);
  if (layout == VehicleLayout::quarter) {
    register_numbers(r, *this,
        {{"vehicle.sprung_mass", &VehicleParams::sprung_mass, "kg", "m_b, sprung mass (eq 1)"},
         {"vehicle.unsprung_mass", &VehicleParams::unsprung_mass, "kg", "m_w, unsprung mass (eq 1)"},
         {"vehicle.tire_stiffness", &VehicleParams::tire_stiffness, "N/m", "k_t, tyre stiffness (eq 1)"},
         {"vehicle.spring_stiffness", &VehicleParams::spring_stiffness, "N/m", "k_s, linear spring rate (eq 2)"},
         {"vehicle.spring_cubic", &VehicleParams::spring_cubic, "N/m^3", "k_n, cubic spring coefficient (eq 2)"},
         {"vehicle.damping", &VehicleParams::damping, "N s/m", "c_p, damping coefficient (eq 1)"}});
  } else {
    CarBody& b = car.body(layout);
    r.number("vehicle.sprung_mass", b.sprung_mass, "kg",
             layout == VehicleLayout::half ? "M, the half body's mass" : "M, the body's mass");
    r.number("vehicle.pitch_inertia", b.pitch_inertia, "kg m^2", "I_yy, the body's pitch inertia about the CG");
    if (layout == VehicleLayout::full)
      r.number("vehicle.roll_inertia", b.roll_inertia, "kg m^2", "I_xx, the body's roll inertia about the CG");
    r.number("vehicle.front_distance", b.front_distance, "m", "a, CG to the front axle");
    r.number("vehicle.rear_distance", b.rear_distance, "m", "b, CG to the rear axle");
    if (layout == VehicleLayout::full) {
      r.number("vehicle.track_width", b.track_width, "m", "t, between the left and right wheels");
      r.number("vehicle.anti_roll_front", b.anti_roll_front, "N/m",
               "front anti-roll bar, the rate between the two front strokes (0: none)");
      r.number("vehicle.anti_roll_rear", b.anti_roll_rear, "N/m",
               "rear anti-roll bar, the rate between the two rear strokes (0: none)");
    }
    describe_corner(r, "front", car.front);
    describe_corner(r, "rear", car.rear);
  }
  r.number("vehicle.gravity", gravity, "m/s^2", "g, for the static tyre load of S_c");
}

}  // namespace raisc
