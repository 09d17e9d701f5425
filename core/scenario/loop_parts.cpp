#include "core/scenario/loop_parts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/estimation/estimator.hpp"

namespace raisc {

const char* to_string(SimStatus s) {
  switch (s) {
    case SimStatus::ok: return "ok";
    case SimStatus::diverged: return "diverged";
    case SimStatus::invalid: return "invalid";
    case SimStatus::error: return "error";
  }
  return "unknown";
}

Metrics finish_metrics(const RunAccumulator<double>& a, double max_u, double sat, const ConstraintLimits& lim,
                       bool ok) {
  Metrics m;
  const double k = a.n > 0 ? 1.0 / a.n : 0.0;
  m.rms_body_acc = std::sqrt(a.acc2 * k);
  m.rms_body_acc_wk = std::sqrt(a.wk2 * k);
  m.vibration_total_value = m.rms_body_acc_wk;  // a_v of the one vertical axis (no rotations)
  m.rms_stroke = std::sqrt(a.stroke2 * k);
  m.rms_force = std::sqrt(a.force2 * k);
  m.rms_tire_load_ratio = std::sqrt(a.tlr2 * k);
  m.rms_wheel_acc = std::sqrt(a.wacc2 * k);
  m.max_abs_stroke = a.max_stroke;
  m.max_abs_force = a.max_force;
  m.max_tire_load_ratio = a.max_tlr;
  m.max_abs_command = max_u;
  m.command_saturation = sat;
  m.constraints_ok = ok && a.max_stroke <= lim.max_stroke && a.max_force <= lim.max_force &&
                     a.max_tlr < lim.max_tire_load_ratio;
  return m;
}

ControlSample::ControlSample(const SimulationSetup& su, int corner)
    : su_(su), noisy_(!su.sensor.noiseless()),
      noise_(su.corners.empty() ? su.sensor_seed : su.corners[static_cast<std::size_t>(corner)].sensor_seed) {
  const Controller& ctrl = su.corners.empty() ? *su.controller : *su.corners[static_cast<std::size_t>(corner)].controller;
  if (ctrl.uses_actuator() && !su.sensors.ideal()) {
    const bool car = !su.corners.empty();
    const CornerSetup* cs = car ? &su.corners[static_cast<std::size_t>(corner)] : nullptr;
    bank_ = std::make_unique<SensorBank>(su.sensors, su.sim.control_period, su.actuator().piston_area,
                                         car ? cs->sensor_seed : su.sensor_seed);
    estimator_ = make_estimator(su.sensors, car ? cs->estimator_model : su.estimator_model, su.estimator_actuator,
                                su.estimator_road, su.sim.control_period);
  }
}

Measurement ControlSample::measure(const Measurement& truth) {
  if (estimator_) return estimator_->update(readings(truth));  // the controller sees estimates only
  if (noisy_) return su_.sensor.measure(truth, noise_);
  return truth;
}

std::string nonfinite_command_message(double t, const Controller& c) {
  std::ostringstream os;
  os << "diverged at t = " << t << " s: controller " << c.name() << " returned a non-finite command";
  return os.str();
}

std::string plant_divergence_message(double t, bool finite, const Controller& c, double dt) {
  std::ostringstream os;
  os << "diverged at t = " << t << " s: plant state " << (finite ? "ran away" : "became non-finite")
     << " (controller " << c.name() << ", dt = " << dt << " s)";
  return os.str();
}

Measurement plant_measurement(const PlantCoeffs<double>& c, const PlantState& s, double xf, double t) {
  Measurement m;
  m.t = t;
  m.stroke = s.stroke();
  m.stroke_rate = s.stroke_rate();
  m.force = s.fa;
  m.body_vel = s.vb;
  m.wheel_vel = s.vw;
  m.body_acc = plant_body_acc(c, s);
  m.wheel_acc = plant_wheel_acc(c, s, xf);
  m.tire_deflection = s.xw - xf;
  return m;
}

Measurement measure_plant(const QuarterCar& p, const PlantState& s, double xf, double t) {
  return plant_measurement(p.coeffs(), s, xf, t);
}

void check_setup(const SimulationSetup& su) {
  const bool car = su.half_car || su.full_car;
  if (car ? (su.half_car && su.full_car) || su.corners.size() != static_cast<std::size_t>(corner_count(su.layout()))
          : !su.plant || !su.road || !su.controller)
    throw ConfigError("simulate: the plant (a quarter car, or a half or full car with one setup per corner), road and "
                      "controller must all be given");
  if (auto e = su.sim.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.limits.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensor.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensors.validate(su.sim.control_period); !e.empty()) throw ConfigError(e);
  const double needs = su.sim.dt * static_cast<double>(su.sim.steps());
  auto covers = [&](const RoadSignal* road, double lead) {
    if (!road) throw ConfigError("simulate: a corner has no road");
    if (road->duration() + 1e-9 < needs + lead)
      throw ConfigError("simulate: road covers " + std::to_string(road->duration()) + " s, the run needs " +
                        std::to_string(su.sim.duration + lead) + " s");
  };
  if (su.preview_points > 0) {
    if (car) throw ConfigError("simulate: road preview runs on the quarter car only");
    if (auto e = su.preview.validate(); !e.empty()) throw ConfigError(e);
    if (auto e = check_preview(su.preview, su.speed, su.sim.control_period); !e.empty()) throw ConfigError(e);
    if (su.preview.points(su.speed, su.sim.control_period) != su.preview_points)
      throw ConfigError("simulate: preview_points does not match the preview's horizon and the controller period");
    covers(su.road, su.preview.reach(su.speed));
  }
  if (!car) return covers(su.road, 0.0);
  for (const CornerSetup& c : su.corners) {
    if (!c.controller) throw ConfigError("simulate: a corner has no controller");
    if (c.controller->law_type() != su.corners[0].controller->law_type() ||
        c.controller->uses_actuator() != su.corners[0].controller->uses_actuator())
      throw ConfigError("simulate: every corner of a car runs one design");
    covers(c.road, c.lead);
  }
}

}  // namespace raisc
