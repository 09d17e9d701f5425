#pragma once
// The closed loop: road -> plant <-> sensors -> estimator -> controller -> metrics.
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

#include "core/control/controller.hpp"
#include "core/model/quarter_car.hpp"
#include "core/road/road_signal.hpp"
#include "core/road/road_config.hpp"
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

struct SimulationSetup {
  const QuarterCar* plant = nullptr;  ///< actuator presence follows the controller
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
  StepObserver on_step;  ///< optional
};

/// What the sensors would read from plant state s over road elevation xf
/// at time t (before noise).
Measurement measure_plant(const QuarterCar& plant, const PlantState& s, double xf, double t);

/// Runs one closed loop. Throws ConfigError for an invalid setup (bad
/// parameters, road too short); numerical failure is a SimResult status.
SimResult simulate(const SimulationSetup& setup, Trace* trace = nullptr);

}  // namespace raisc
