#pragma once
// The whole configuration of one closed-loop run, as a YAML file says it:
//
//   vehicle:    VehicleParams      (eq 1-2, Sect 4.1)
//   actuator:   ActuatorParams     (eq 6-7, Sect 4.1)
//   road:       RoadConfig         (eq 3-5)
//   simulation: SimulationParams
//   controller: ControllerConfig   (eq 10-22 and the baselines)
//   sensor:     SensorParams       (Table 5 noise)
//   limits:     ConstraintLimits   (Sect 2)
//   preview:    PreviewParams      (the look-ahead road sensor, docs/preview.md)
//
// Parsing is strict (config/yaml_config.hpp): unknown keys, wrong types and
// bad values are errors with file:line:column and the dotted path.
#include "core/control/controller_config.hpp"
#include "core/config/field_registry.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"
#include "core/road/road_config.hpp"
#include "core/sensor/preview_sensor.hpp"
#include "core/sensor/sensor.hpp"
#include "core/sensor/sensor_suite.hpp"
#include "core/scenario/simulation_params.hpp"

namespace raisc {

struct ScenarioConfig {
  VehicleParams vehicle;
  ActuatorParams actuator;
  RoadConfig road;
  SimulationParams simulation;
  ControllerConfig controller;
  SensorParams sensor;   ///< suite ideal: additive noise on the true states (legacy, Table 5)
  SensorSuite sensors;   ///< which sensors the car carries and the estimator (docs/sensors.md)
  ConstraintLimits limits;
  PreviewParams preview;  ///< off by default

  /// The preview buffer's points (PreviewParams::points at the road's speed
  /// and the controller period; 0 without preview).
  int preview_points() const;

  /// Every key of this configuration, bound to its members. The
  /// controller keys are those of the current controller.type.
  FieldRegistry registry();
  /// First rule broken, as "dotted.path = value: rule"; empty when valid.
  std::string validate() const;
};

}  // namespace raisc
