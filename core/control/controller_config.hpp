#pragma once
// The YAML section `controller:`: which design runs and its parameters.
// Each design's parameters are a plain struct with defaults, a validity
// check and (for tuned gains) ranges; `controller.type` picks the design
// and only that design's keys are accepted.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/ann.hpp"
#include "core/control/controller.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/control/hybrid_hook.hpp"
#include "core/control/ihosm.hpp"
#include "core/control/lqr.hpp"
#include "core/control/raisc_controller.hpp"
#include "core/control/skyhook.hpp"
#include "core/model/actuator_params.hpp"
#include "core/model/vehicle_params.hpp"

namespace raisc {

struct ConstantParams {
  double valve_command = 0.0;  ///< U held for the whole run [m]
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

struct ControllerConfig {
  std::string type = "passive";
  ConstantParams constant;
  HosmParams hosm;
  IhosmParams ihosm;
  AnnParams ann;
  SkyhookParams skyhook;
  LqrParams lqr;
  RaiscParams raisc;  ///< with hosm: the law's exponents (its gains come from the database)
  HybridHookParams hybrid;

  /// Registers controller.type and the keys of the selected design.
  void describe(FieldRegistry& r);
  std::string validate() const;

  /// The tuned gains of the selected design (keys relative to
  /// `controller.`), with ranges; empty for passive and constant.
  std::vector<GainRange> gain_ranges() const;
  std::vector<double> gains() const;
  /// Writes the selected design's tuned gains (gain_ranges()' order, each
  /// already in its range) into its typed parameters.
  void set_gains(const std::vector<double>& x);
  /// The Measurement channels the selected design reads (stroke,
  /// stroke_rate, force, body_vel, wheel_vel, body_acc, wheel_acc,
  /// tire_deflection); with a realistic sensor suite the estimator must
  /// provide each (core/estimation/estimator.hpp).
  std::vector<std::string> needs() const;
};

/// Names of every controller type.
const std::vector<std::string>& controller_types();

/// The model a controller is designed on (what it believes the plant is:
/// the nominal parameters, which may differ from the simulated plant's).
struct DesignModel {
  VehicleParams vehicle;
  ActuatorParams actuator;
  /// The vehicle speed of the run [m/s] (the road's; a condition, not a
  /// design choice): RAISC's classifier needs it for iso_psd and for
  /// speed-scaled features. NaN: not known.
  double speed = std::numeric_limits<double>::quiet_NaN();
  /// The run's road preview (core/sensor/preview_sensor.hpp), a condition
  /// too: the buffer's points n + 1 (0: no preview), one every
  /// control_period [s]. A design that uses preview (ControllerKind::preview)
  /// is built for it; the configuration refuses preview for the others.
  int preview_points = 0;
  int preview_lead = 0;  ///< of those, the first ones the design skips (PreviewParams::lead_points)
  double control_period = 0.0;
};

struct ControllerData;

/// Builds the configured controller (controller_registry.hpp); `data` holds
/// what a design reads from files (RAISC), loaded by the scenario layer
/// (core/scenario/controller_data.hpp). Throws ConfigError for invalid
/// parameters.
std::unique_ptr<Controller> make_controller(const ControllerConfig& cfg, const DesignModel& model, const ControllerData& data);

}  // namespace raisc
