#pragma once
// What a controller can see at a sample instant. The paper's state feedback
// (Sect 3.2) is stroke, stroke rate and actuator force; the other channels
// are there for designs that need them (skyhook: body velocity; LQR: full
// state; the classifier: wheel acceleration). All in SI units, positive up,
// stroke = x_b - x_w, tyre deflection = x_w - x_f.
namespace raisc {

struct Measurement {
  double t = 0.0;                ///< [s]
  double stroke = 0.0;           ///< x_b - x_w [m]
  double stroke_rate = 0.0;      ///< xb_dot - xw_dot [m/s]
  double force = 0.0;            ///< F_a [N]
  double body_vel = 0.0;         ///< xb_dot [m/s]
  double wheel_vel = 0.0;        ///< xw_dot [m/s]
  double body_acc = 0.0;         ///< xb_ddot [m/s^2]
  double wheel_acc = 0.0;        ///< xw_ddot [m/s^2]
  double tire_deflection = 0.0;  ///< x_w - x_f [m]
};

/// The same channels per lane when T is a lane vector (a double for one
/// run): what the controller sees at a sample, as the loop, the estimators
/// in lanes and the laws (control_law.hpp's LawInput) pass it on.
template <class T>
struct ControllerView {
  T stroke{}, stroke_rate{}, force{}, tire_deflection{};
  T body_vel{}, wheel_vel{}, body_acc{}, wheel_acc{};
};

}  // namespace raisc
