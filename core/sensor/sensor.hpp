#pragma once
// Sensor model: additive zero-mean Gaussian noise, standard deviation per
// measured channel (Table 5 uses stroke noise 2.5e-3 and 5e-3 m), drawn at
// each controller sample from a seeded Rng.
#include <string>

#include "core/config/field_registry.hpp"

#include "core/sensor/measurement.hpp"
#include "core/random/rng.hpp"

namespace raisc {

struct SensorParams {
  double stroke_noise = 0.0;           ///< [m]
  double stroke_rate_noise = 0.0;      ///< [m/s]
  double force_noise = 0.0;            ///< [N]
  double body_vel_noise = 0.0;         ///< [m/s]
  double wheel_vel_noise = 0.0;        ///< [m/s]
  double body_acc_noise = 0.0;         ///< [m/s^2]
  double wheel_acc_noise = 0.0;        ///< [m/s^2]
  double tire_deflection_noise = 0.0;  ///< [m]

  bool noiseless() const;
  std::string validate() const;
  /// Registers the sensor.* keys (path, unit, meaning).
  void describe(FieldRegistry& r);
  /// Adds noise to every channel with a non-zero standard deviation (the
  /// draws happen in the channel order above, only for noisy channels).
  Measurement measure(const Measurement& truth, Rng& rng) const;
};

}  // namespace raisc
