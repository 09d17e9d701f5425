#include "core/model/car_params.hpp"

namespace raisc {

const char* to_string(VehicleLayout l) {
  switch (l) {
    case VehicleLayout::quarter: return "quarter";
    case VehicleLayout::half: return "half";
    case VehicleLayout::full: return "full";
  }
  return "quarter";
}

const std::vector<std::string>& vehicle_layout_names() {
  static const std::vector<std::string> names{"quarter", "half", "full"};
  return names;
}

int corner_count(VehicleLayout l) { return l == VehicleLayout::quarter ? 1 : l == VehicleLayout::half ? 2 : 4; }

const char* corner_name(VehicleLayout l, int i) {
  if (l == VehicleLayout::quarter) return "";
  if (l == VehicleLayout::half) return i == 0 ? "front" : "rear";
  static const char* const names[4] = {"front_left", "front_right", "rear_left", "rear_right"};
  return names[i];
}

std::array<double, 2> CarParams::position(VehicleLayout l, int i) const {
  const CarBody& b = body(l);
  const double x = is_front(l, i) ? b.front_distance : -b.rear_distance;
  if (l != VehicleLayout::full) return {x, 0.0};
  return {x, (i % 2 == 0 ? 0.5 : -0.5) * b.track_width};
}

double CarParams::sprung_share(VehicleLayout l, int i) const {
  const CarBody& b = body(l);
  const double axle = (is_front(l, i) ? b.rear_distance : b.front_distance) / (b.front_distance + b.rear_distance);
  return b.sprung_mass * axle / (l == VehicleLayout::full ? 2.0 : 1.0);
}

double CarParams::lead_time(VehicleLayout l, int i, double speed) const {
  const CarBody& b = body(l);
  return is_front(l, i) ? (b.front_distance + b.rear_distance) / speed : 0.0;
}

}  // namespace raisc
