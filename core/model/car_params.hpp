#pragma once
// The whole vehicle (docs/vehicle.md): vehicle.layout quarter (the paper's
// quarter car, VehicleParams' own fields), half (bounce and pitch, a front
// and a rear axle) or full (bounce, pitch and roll, four corners).
//
// The body is rigid; small angles. x forward, y to the left, z up, from the
// centre of gravity; pitch theta > 0 lifts the front, roll phi > 0 lifts
// the left side. The body's vertical displacement over corner i at (x_i, y_i):
//
//   z_i = z + x_i theta + y_i phi                                     (V1)
//
// Each corner is the paper's corner (eq 1-2 spring and damper, eq 6-7 valve
// actuator, a tyre spring) between the body at z_i and its own wheel.
#include <array>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"

namespace raisc {

enum class VehicleLayout { quarter, half, full };
/// "quarter", "half", "full".
const char* to_string(VehicleLayout l);
/// The layouts' names, in order.
const std::vector<std::string>& vehicle_layout_names();
/// Number of corners: 1, 2 (front, rear), 4 (front left, front right, rear left, rear right).
int corner_count(VehicleLayout l);
/// A corner's name in column names: "" (quarter), front, rear, front_left, ...
const char* corner_name(VehicleLayout l, int corner);

/// One corner's suspension and wheel (eq 1-2 with the quarter car's names).
/// Defaults: the paper's quarter car (Sect 4.1).
struct CornerParams {
  double unsprung_mass = 40.0;        ///< m_w [kg]
  double spring_stiffness = 18000.0;  ///< k_s [N/m]
  double spring_cubic = 1800.0;       ///< k_n [N/m^3] (VehicleParams::spring_cubic)
  double damping = 1000.0;            ///< c_p [N s/m]
  double tire_stiffness = 268000.0;   ///< k_t [N/m]
};

/// The rigid body of a half or full car. Defaults (docs/vehicle.md): a
/// sedan whose four corners carry the paper's quarter car's 342.5 kg
/// (a = b, so every corner's static load is the paper's); the inertias are
/// a mid-size sedan's (dynamic index I_yy / (M a b) = 0.84).
struct CarBody {
  double sprung_mass = 1370.0;     ///< M [kg] (half car: the half body)
  double pitch_inertia = 2100.0;   ///< I_yy [kg m^2] about the CG
  double roll_inertia = 460.0;     ///< I_xx [kg m^2] about the CG (full car)
  double front_distance = 1.35;    ///< a, CG to the front axle [m]
  double rear_distance = 1.35;     ///< b, CG to the rear axle [m]
  double track_width = 1.5;        ///< t [m] (full car)
  /// Anti-roll bar per axle (full car) as the vertical rate between the
  /// axle's two strokes [N/m]: F_left = -k (d_left - d_right) on the body,
  /// the opposite on the right; roll stiffness k t^2 [N m/rad]. 0: none.
  double anti_roll_front = 0.0;
  double anti_roll_rear = 0.0;
};

/// A half or full car: its body and its axles' corners.
struct CarParams {
  CarBody half{685.0, 1050.0, 0.0, 1.35, 1.35, 0.0, 0.0, 0.0};
  CarBody full;
  CornerParams front, rear;

  /// The body of layout l (half or full).
  const CarBody& body(VehicleLayout l) const { return l == VehicleLayout::half ? half : full; }
  CarBody& body(VehicleLayout l) { return l == VehicleLayout::half ? half : full; }
  /// Corner i's parameters (the front's or the rear's).
  const CornerParams& corner(VehicleLayout l, int i) const { return is_front(l, i) ? front : rear; }
  static bool is_front(VehicleLayout l, int i) { return l == VehicleLayout::half ? i == 0 : i < 2; }
  /// Corner i's position from the CG [m]: x forward (a, -b), y left (+-t/2; 0 for the half car).
  std::array<double, 2> position(VehicleLayout l, int i) const;
  /// The body mass over corner i in static equilibrium [kg]: M b / (a + b)
  /// at the front, M a / (a + b) at the rear, shared by the axle's corners.
  double sprung_share(VehicleLayout l, int i) const;
  /// How far ahead on its track corner i runs [s] at `speed` [m/s]: the
  /// front axle (a + b) / v, the rear 0 (the road is the rear wheels'
  /// track; the front wheels read it a wheelbase ahead).
  double lead_time(VehicleLayout l, int i, double speed) const;
};

}  // namespace raisc
