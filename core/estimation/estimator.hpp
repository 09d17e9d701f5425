#pragma once
// State estimation between the sensors and the controller: every active
// design reads its inputs (core/sensor/measurement.hpp) through the
// configured estimator when the sensor suite is realistic (`sensors.estimator`):
//
//   direct  the measured channels as they are: stroke, force (P_L A_p), both
//           accelerometers; the stroke rate as the backward difference of the
//           measured stroke (what a design gets without an estimator).
//   kalman  a steady-state Kalman filter on the linearised quarter car
//           with the force, the sensors' offsets and low-pass as states
//           (kalman_estimator.hpp): every channel, from the accelerometers,
//           the stroke and the load pressure.
//   levant  Levant's robust exact differentiator on the measured stroke
//           (levant_differentiator.hpp): stroke and stroke rate; force and
//           accelerations as measured.
//
// Constraints and metrics are always judged on the true state; only the
// controller sees estimates. The classifier (RAISC) reads the measured
// accelerometer, noisy and band-limited.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/estimation/kalman_estimator.hpp"
#include "core/estimation/levant_differentiator.hpp"
#include "core/estimation/stroke_clock.hpp"
#include "core/sensor/measurement.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/quarter_car.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/road/road_config.hpp"
#include "core/sensor/sensor_suite.hpp"

namespace raisc {

/// What a lane simulator needs to run Kalman filters (kalman) in lanes:
/// the filter, whose recursion (QuarterCarKalman::phase_step, the delay's
/// held_back and predictor) the lanes run, the state from zero; which
/// readings y holds (by QuarterCarKalman::Channel, in that order); and the
/// design model's valve law for q = lambda_1(F_a, U) U at the force the
/// filter reports (eq 35 with the flow's sign kept, plant_lambda1).
struct KalmanLanes {
  const QuarterCarKalman* filter = nullptr;
  std::array<bool, QuarterCarKalman::kChannels> fitted{};
  PlantCoeffs<double> model{};  ///< the design model's car and valve, for plant_lambda1
};

/// What a lane simulator needs to run `levant` in lanes: the stroke's
/// timing (its clock) and the differentiator's constants, from zero.
struct LevantLanes {
  StrokeTiming timing;
  LevantCoeffs coeffs;
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual std::string name() const = 0;
  /// The controller's view at this sample, from this sample's readings.
  virtual Measurement update(const SensorReadings& y) = 0;
  /// The valve opening U [m] applied after this sample (held until the
  /// next one): an estimator with an actuator model predicts the force from it.
  virtual void applied(double /*u*/) {}
  /// The Kalman filter's parts (KalmanLanes), whose update() and applied()
  /// are exactly that recursion and read-out; nullopt for every other
  /// estimator.
  virtual std::optional<KalmanLanes> kalman_lanes() const { return std::nullopt; }
  /// `direct`'s stroke timing, whose StrokeDifference is its update() on
  /// the readings (the readings passed on as they are); nullopt for every
  /// other estimator.
  virtual std::optional<StrokeTiming> direct_lanes() const { return std::nullopt; }
  /// `levant`'s parts (LevantLanes), whose StrokeClock, levant_update and
  /// levant_carry are its update(); nullopt for every other estimator.
  virtual std::optional<LevantLanes> levant_lanes() const { return std::nullopt; }
};

/// The estimators by name: the one list `sensors.estimator` accepts. A new
/// estimator is a class here and one entry in estimator_kinds().
struct EstimatorKind {
  std::string name, doc;
  /// The channels it derives beyond the fitted sensors' own readings.
  std::function<std::vector<std::string>(const SensorSuite&)> derived;
  /// (suite, design model's car and actuator, road, controller period [s]).
  std::function<std::unique_ptr<Estimator>(const SensorSuite&, const VehicleParams&, const ActuatorParams&,
                                           const RoadConfig&, double)>
      make;
};
const std::vector<EstimatorKind>& estimator_kinds();
const EstimatorKind* find_estimator_kind(const std::string& name);
std::vector<std::string> estimator_names();

/// The Measurement channels (stroke, stroke_rate, force, body_vel,
/// wheel_vel, body_acc, wheel_acc, tire_deflection) the configured
/// estimator provides from the fitted sensors.
std::vector<std::string> estimator_provides(const SensorSuite& s);

/// The estimator of a realistic suite for one run (a fresh state).
/// Throws ConfigError when the fitted sensors cannot feed it.
std::unique_ptr<Estimator> make_estimator(const SensorSuite& s, const VehicleParams& v, const ActuatorParams& a,
                                          const RoadConfig& road, double control_period);

}  // namespace raisc
