#pragma once
// The outcome of one closed-loop run: a status and metrics that are always
// finite. A run that diverges is a result (status diverged, message
// "diverged at t = ..."), with the metrics of the part that was finite.
#include <array>
#include <string>

namespace raisc {

/// A run's outcome, printed by name (to_string): ok; diverged (the plant
/// left its valid range); invalid (a configuration rule broken: the run did
/// not start); error (anything else that stopped it).
enum class SimStatus { ok, diverged, invalid, error };
const char* to_string(SimStatus s);

/// One corner's metrics of a half or full car (the quarter car's, over
/// that corner; S_c against the corner's own static load).
struct CornerMetrics {
  double rms_body_acc = 0.0;         ///< RMS acceleration of the body over the corner [m/s^2]
  double max_abs_stroke = 0.0;       ///< [m]
  double rms_stroke = 0.0;           ///< [m]
  double max_abs_force = 0.0;        ///< [N]
  double rms_force = 0.0;            ///< [N]
  double max_tire_load_ratio = 0.0;  ///< [-]
  double rms_tire_load_ratio = 0.0;  ///< [-]
  double rms_wheel_acc = 0.0;        ///< [m/s^2]
  bool operator==(const CornerMetrics&) const = default;
};

/// A run's metrics. For a half or full car (docs/vehicle.md "Metrics") the
/// quarter car's fields hold the whole vehicle: rms_body_acc and
/// rms_body_acc_wk the heave at the CG, every stroke, force, tyre and wheel
/// field the worst corner's (so a constraint on them holds at every corner);
/// the rotations and each corner's own values follow.
struct Metrics {
  double rms_body_acc = 0.0;         ///< RMS xb_ddot [m/s^2]
  double rms_body_acc_wk = 0.0;      ///< ISO 2631-1 Wk-weighted RMS xb_ddot [m/s^2]
  double max_abs_stroke = 0.0;       ///< max |x_b - x_w| [m]
  double rms_stroke = 0.0;           ///< [m]
  double max_abs_force = 0.0;        ///< max |F_a| [N]
  double rms_force = 0.0;            ///< [N]
  double max_tire_load_ratio = 0.0;  ///< max S_c [-]
  double rms_tire_load_ratio = 0.0;  ///< [-]
  double rms_wheel_acc = 0.0;        ///< RMS xw_ddot [m/s^2]
  double max_abs_command = 0.0;      ///< max |U| applied [m]
  double command_saturation = 0.0;   ///< fraction of samples at the valve limit [-]
  bool constraints_ok = false;       ///< stroke, force and S_c limits all met (and status ok)
  double rms_heave_acc = 0.0;        ///< half and full car: RMS z_ddot at the CG [m/s^2]
  double rms_pitch_acc = 0.0;        ///< RMS theta_ddot [rad/s^2]
  double rms_roll_acc = 0.0;         ///< full car: RMS phi_ddot [rad/s^2]
  double rms_pitch_acc_we = 0.0;     ///< ISO 2631-1 We-weighted RMS theta_ddot [rad/s^2]
  double rms_roll_acc_we = 0.0;      ///< We-weighted RMS phi_ddot [rad/s^2]
  double vibration_total_value = 0.0;  ///< ISO 2631-1 a_v of Wk heave, We pitch and roll [m/s^2]
  std::array<CornerMetrics, 4> corner{};  ///< half car: front, rear; full car: FL, FR, RL, RR

  /// Every field equal (the closed loop in lanes's bit-identity checks).
  bool operator==(const Metrics&) const = default;
};

struct SimResult {
  SimStatus status = SimStatus::ok;
  std::string message;   ///< empty when ok
  double t_end = 0.0;    ///< time reached [s]
  long steps = 0;        ///< RK4 steps taken
  Metrics metrics;
};

}  // namespace raisc
