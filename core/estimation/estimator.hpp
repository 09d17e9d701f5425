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
#include <span>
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
#include "core/simd/lanes.hpp"

namespace raisc {

class Estimator;
/// A lane group's estimators, one a lane, all of one kind (same_lanes).
using LaneEstimators = std::span<const Estimator* const>;

/// A lane group's estimators run in lanes (W a lane vector), their states
/// their own: the same recursion as each lane's scalar update(), bit for bit.
/// Built and called only in lane-flag translation units (the loop and
/// estimator_lanes.cpp).
template <class W>
class EstimatorLanes {
 public:
  virtual ~EstimatorLanes() = default;
  /// The controller's view at this sample from the readings by channel
  /// (QuarterCarKalman::Channel order: body_acc, wheel_acc, stroke [SI],
  /// force = P_L A_p [N]; 0 for a channel not fitted): every field of out.
  virtual void update(const W* reading, ControllerView<W>& out) = 0;
  /// The valve opening U [m] applied after this sample.
  virtual void applied(const W& /*u*/) {}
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
  /// Whether another lane's estimator runs in one lane group with this
  /// one (the same kind and recursion: phases, delays, timing). False for a
  /// kind with no lane form.
  virtual bool same_lanes(const Estimator& /*other*/) const { return false; }
  /// Whether its lanes need the readings from the sensors in lanes
  /// (SensorLanes: one timing); false when each lane's own bank may feed them.
  virtual bool needs_sensor_lanes() const { return true; }
  /// The group's estimators in lanes, from e (each same_lanes as this, e[0]
  /// may be this) at their initial state; nullptr for a kind with no lane
  /// form (the loop then runs each lane's update()).
  virtual std::unique_ptr<EstimatorLanes<simd::Vec>> lanes(LaneEstimators, Width<simd::Vec>) const { return nullptr; }
  virtual std::unique_ptr<EstimatorLanes<simd::PairVec>> lanes(LaneEstimators, Width<simd::PairVec>) const {
    return nullptr;
  }
  virtual std::unique_ptr<EstimatorLanes<simd::TripleVec>> lanes(LaneEstimators, Width<simd::TripleVec>) const {
    return nullptr;
  }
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
