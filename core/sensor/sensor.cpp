#include "core/sensor/sensor.hpp"

#include <cmath>

namespace raisc {
namespace {
template <class F>
void each_channel(const SensorParams& p, F&& f) {
  f("sensor.stroke_noise", p.stroke_noise, &Measurement::stroke);
  f("sensor.stroke_rate_noise", p.stroke_rate_noise, &Measurement::stroke_rate);
  f("sensor.force_noise", p.force_noise, &Measurement::force);
  f("sensor.body_vel_noise", p.body_vel_noise, &Measurement::body_vel);
  f("sensor.wheel_vel_noise", p.wheel_vel_noise, &Measurement::wheel_vel);
  f("sensor.body_acc_noise", p.body_acc_noise, &Measurement::body_acc);
  f("sensor.wheel_acc_noise", p.wheel_acc_noise, &Measurement::wheel_acc);
  f("sensor.tire_deflection_noise", p.tire_deflection_noise, &Measurement::tire_deflection);
}
}  // namespace

bool SensorParams::noiseless() const {
  bool quiet = true;
  each_channel(*this, [&](const char*, double sd, auto) { quiet = quiet && sd == 0.0; });
  return quiet;
}

std::string SensorParams::validate() const {
  std::string err;
  each_channel(*this, [&](const char* path, double sd, auto) {
    if (err.empty() && !(std::isfinite(sd) && sd >= 0.0))
      err = std::string(path) + " = " + std::to_string(sd) +
            ": must be a finite standard deviation >= 0";
  });
  return err;
}

Measurement SensorParams::measure(const Measurement& truth, Rng& rng) const {
  Measurement m = truth;
  each_channel(*this, [&](const char*, double sd, double Measurement::*field) {
    if (sd > 0.0) m.*field += sd * rng.normal();
  });
  return m;
}

void SensorParams::describe(FieldRegistry& r) {
  register_numbers(r, *this,
      {{"sensor.stroke_noise", &SensorParams::stroke_noise, "m", "std of noise on x_b - x_w (Table 5)"},
       {"sensor.stroke_rate_noise", &SensorParams::stroke_rate_noise, "m/s", "std of noise on xb_dot - xw_dot"},
       {"sensor.force_noise", &SensorParams::force_noise, "N", "std of noise on F_a"},
       {"sensor.body_vel_noise", &SensorParams::body_vel_noise, "m/s", "std of noise on xb_dot"},
       {"sensor.wheel_vel_noise", &SensorParams::wheel_vel_noise, "m/s", "std of noise on xw_dot"},
       {"sensor.body_acc_noise", &SensorParams::body_acc_noise, "m/s^2", "std of noise on xb_ddot"},
       {"sensor.wheel_acc_noise", &SensorParams::wheel_acc_noise, "m/s^2", "std of noise on xw_ddot"},
       {"sensor.tire_deflection_noise", &SensorParams::tire_deflection_noise, "m", "std of noise on x_w - x_f"}});
}

}  // namespace raisc
