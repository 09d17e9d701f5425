#pragma once
// The closed loop: road -> plant <-> sensors -> estimator -> controller -> metrics,
// written once (closed_loop.cpp) as a template over the number type: a run
// alone is the loop with one lane (double); many runs share lane groups of
// up to simd::kGroupLanes runs in lockstep (one vector, or a simd::Pair of
// two or three whose operations alternate so that their latencies overlap),
// one scenario per lane. Each lane's SimResult equals the run alone bit for
// bit: the same operations in the same order (the templates of
// quarter_car.hpp, the laws' own, core/simd/lanes.hpp), so results do not
// depend on which lane or group a scenario lands in.
//
// The law is the design's own (Controller::lanes, control_law.hpp); the
// loop never asks which design it runs. What the controller sees: the true
// state (the ideal, noiseless suite) in lanes; the realistic suite's sensors
// and its estimator in lanes when every lane's estimator is a Kalman filter
// of one recursion, `direct` or `levant` of one stroke timing and every
// lane's sensors are the same (SensorLanes); otherwise each lane's own
// sensor bank and estimator, lane by lane. A lane's step observer and trace
// are called with that lane's values. A lane that diverges keeps its result
// and is masked (its state zeroed, its sums no longer read, its law
// stopped); the loop ends when every lane is done.
//
// The plant is integrated by classical RK4 with step dt; the controller is
// sampled every control_period (an integer multiple of dt) and its command
// is held in between (zero-order hold) and limited to the valve's largest
// opening. The plant starts at rest in static equilibrium over the road
// (x_b = x_w = x_f(0)), plus simulation.initial_stroke on x_b. After every
// step the state is checked; a non-finite or runaway state (|x| > 1e3 m or
// |F_a| > 1e9 N) ends the run with status diverged.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/control/controller.hpp"
#include "core/model/car_model.hpp"
#include "core/model/quarter_car.hpp"
#include "core/road/road_signal.hpp"
#include "core/road/road_config.hpp"
#include "core/sensor/preview_sensor.hpp"
#include "core/sensor/sensor.hpp"
#include "core/sensor/sensor_suite.hpp"
#include "core/scenario/sim_result.hpp"
#include "core/scenario/simulation_params.hpp"
#include "core/scenario/trace.hpp"

namespace raisc {

/// Called after every plant step with t [s], the body and wheel
/// accelerations [m/s^2] and the road class under the tyre (signal capture
/// for the classifier, online monitors).
using StepObserver = std::function<void(double t, double body_acc, double wheel_acc, char road_class)>;

/// One corner of a half or full car: the track under its wheel and how far
/// ahead on it the wheel runs, its controller (designed on the corner's
/// quarter car) and what its estimator is designed on, its sensors' seed.
struct CornerSetup {
  const RoadSignal* road = nullptr;   ///< must cover [0, duration + lead]
  double lead = 0.0;                  ///< [s] (CarParams::lead_time)
  const Controller* controller = nullptr;
  VehicleParams estimator_model;      ///< the corner's quarter car (VehicleParams::corner_car)
  std::uint64_t sensor_seed = 0;
};

/// A run. The quarter car: plant, road, controller, estimator_model and
/// sensor_seed. A half or full car: half_car or full_car and one
/// CornerSetup per corner (its road, controller, estimator model and seed);
/// the rest is shared by the corners.
struct SimulationSetup {
  const QuarterCar* plant = nullptr;  ///< actuator presence follows the controller
  const CarModel<2>* half_car = nullptr;
  const CarModel<4>* full_car = nullptr;
  std::vector<CornerSetup> corners;
  const RoadSignal* road = nullptr;   ///< must cover [0, duration]
  const Controller* controller = nullptr;
  SensorParams sensor;                ///< suite ideal: additive noise on the true states
  SensorSuite sensors;                ///< suite realistic: the sensors and the estimator
  VehicleParams estimator_model;      ///< the car the estimator is designed on (the design model)
  ActuatorParams estimator_actuator;  ///< and its actuator (the force model)
  RoadConfig estimator_road;          ///< the road class and speed its process noise assumes
  std::uint64_t sensor_seed = 0;      ///< seed of the sensor noise stream
  SimulationParams sim;
  ConstraintLimits limits;
  StepObserver on_step;  ///< optional (a half or full car's: corner 0's wheel and the body over it)
  /// The look-ahead road sensor (the quarter car's): off when
  /// preview_points is 0; else its buffer's points, the car's speed [m/s]
  /// and the sensor's seed. The road must cover the run and preview.reach.
  PreviewParams preview;
  int preview_points = 0;
  double speed = 0.0;
  std::uint64_t preview_seed = 0;

  VehicleLayout layout() const {
    return half_car ? VehicleLayout::half : full_car ? VehicleLayout::full : VehicleLayout::quarter;
  }
  /// Every corner's actuator (the quarter car's, or the car's).
  const ActuatorParams& actuator() const {
    return half_car ? half_car->actuator() : full_car ? full_car->actuator() : plant->actuator();
  }
  /// The controller of corner 0 (the quarter car's own): the run's design.
  const Controller* design() const { return corners.empty() ? controller : corners[0].controller; }
};

/// What the sensors would read from plant state s over road elevation xf
/// at time t (before noise).
Measurement measure_plant(const QuarterCar& plant, const PlantState& s, double xf, double t);

/// Runs one closed loop (the loop with one lane). Throws ConfigError for an
/// invalid setup (bad parameters, road too short); numerical failure is a
/// SimResult status.
SimResult simulate(const SimulationSetup& setup, Trace* trace = nullptr);

/// Whether a setup can share a lane group with `first`: the same law
/// (Controller::law_type), both with or both without the actuator, the same
/// simulation step, length, controller period and settle time, and as many
/// preview points (step observers are called lane by lane, so they do not
/// matter).
bool lane_compatible(const SimulationSetup& first, const SimulationSetup& other);

/// Runs every setup (any number; compatible ones in groups of up to
/// kGroupLanes, one vector for kLanes or fewer, a pair for 2 kLanes or
/// fewer, a triple above; a setup with no compatible company alone, which
/// tabulates no road) and returns their results in order.
/// Throws ConfigError for an invalid setup, as simulate() does.
std::vector<SimResult> simulate_lanes(const std::vector<SimulationSetup>& setups);

/// The widest lane group of this build (simd::kGroupLanes: CMake's
/// RAISC_LANES and RAISC_GROUP_VECTORS): the batch evaluator's group size.
int lane_count();

}  // namespace raisc
