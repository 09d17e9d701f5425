#include "core/scenario/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/estimation/estimator.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/signal/wk_weighting.hpp"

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

ControlSample::ControlSample(const SimulationSetup& su)
    : su_(su), noisy_(!su.sensor.noiseless()), noise_(su.sensor_seed) {
  if (su.controller->uses_actuator() && !su.sensors.ideal()) {
    bank_ = std::make_unique<SensorBank>(su.sensors, su.sim.control_period, su.plant->actuator().piston_area,
                                         su.sensor_seed);
    estimator_ = make_estimator(su.sensors, su.estimator_model, su.estimator_actuator, su.estimator_road,
                                su.sim.control_period);
  }
}

Measurement ControlSample::measure(const PlantState& s, double xf, double t) {
  if (estimator_) return estimator_->update(readings(s, xf, t));  // the controller sees estimates only
  Measurement m = measure_plant(*su_.plant, s, xf, t);
  if (noisy_) m = su_.sensor.measure(m, noise_);
  return m;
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

Measurement measure_plant(const QuarterCar& p, const PlantState& s, double xf, double t) {
  Measurement m;
  m.t = t;
  m.stroke = s.stroke();
  m.stroke_rate = s.stroke_rate();
  m.force = s.fa;
  m.body_vel = s.vb;
  m.wheel_vel = s.vw;
  m.body_acc = p.body_acc(s);
  m.wheel_acc = p.wheel_acc(s, xf);
  m.tire_deflection = s.xw - xf;
  return m;
}

namespace {

template <bool kActuator>
SimResult run(const SimulationSetup& su, const RoadSampler& xf, Trace* trace) {
  const QuarterCar& plant = *su.plant;
  const Controller& ctrl = *su.controller;
  const SimulationParams& sp = su.sim;
  const long nsteps = sp.steps();
  const long every = sp.control_every();
  const long decim = sp.trace_decimation;
  const double h = sp.dt;
  const double umax = plant.actuator().max_valve_opening;
  const long settle_step = std::lround(std::ceil(sp.settle_time / h - 1e-9));
  ControlSample sample(su);

  PlantState s;
  s.xb = xf(0) + sp.initial_stroke;
  s.xw = xf(0);
  ControllerState cs;
  ctrl.reset(cs);
  WkFilter wk(1.0 / h);
  RunAccumulator<double> acc;
  double u = 0.0, max_u = 0.0;
  long samples = 0, saturated = 0;

  // Per step, the work beside the RK4 chain: the metrics (after the settle
  // time), the observer and the trace. Inlined into the loop, so that the
  // state stays in registers; the road at t is the previous step's road at
  // t + h (the same sample, so the same bits), and the controller and the
  // trace are due on countdowns, not on an integer division per step.
  const bool observe = static_cast<bool>(su.on_step);
  long trace_in = 0;
  auto record = [&](long n, double t, double xfn) __attribute__((always_inline)) {
    const double ab = plant.body_acc(s);
    const double wab = wk.step(ab);
    if (observe) su.on_step(t, ab, plant.wheel_acc(s, xfn), su.road->label_at(t));
    if (n >= settle_step) {
      const double d = s.stroke();
      const double tlr = plant.tire_load_ratio(s, xfn);
      acc.add(ab, wab, d, s.fa, tlr, plant.wheel_acc(s, xfn));
    }
    if (trace && trace_in-- == 0) {
      trace_in = decim - 1;
      trace->rows.push_back({t, xfn, s.xb, s.vb, s.xw, s.vw, s.fa, s.stroke(), ab,
                             plant.wheel_acc(s, xfn), u, plant.tire_load_ratio(s, xfn),
                             su.road->label_at(t), ctrl.mode(cs)});
    }
  };

  double xf0 = xf(0);
  long control_in = 0;
  for (long n = 0; n < nsteps; ++n) {
    const double t = h * static_cast<double>(n);
    if constexpr (kActuator) {
      if (control_in-- == 0) {
        control_in = every - 1;
        const double raw = sample.command(s, xf0, t, cs);
        u = std::isfinite(raw) ? std::clamp(raw, -umax, umax) : 0.0;
        sample.applied(u);
        if (!std::isfinite(raw)) {
          SimResult r;
          r.status = SimStatus::diverged;
          r.message = nonfinite_command_message(t, ctrl);
          r.t_end = t;
          r.steps = n;
          r.metrics = finish_metrics(acc, max_u, samples ? double(saturated) / samples : 0.0, su.limits, false);
          return r;
        }
        ++samples;
        if (std::abs(u) >= umax) ++saturated;
        max_u = std::max(max_u, std::abs(u));
      }
    }
    record(n, t, xf0);
    const double xfm = xf(2 * n + 1), xf1 = xf(2 * n + 2);
    plant.rk4_step<kActuator>(s, xf0, xfm, xf1, u, h);
    xf0 = xf1;
    if (plant_diverged(s)) {
      SimResult r;
      r.status = SimStatus::diverged;
      r.message = plant_divergence_message(h * static_cast<double>(n + 1), plant_finite(s), ctrl, h);
      r.t_end = h * static_cast<double>(n + 1);
      r.steps = n + 1;
      r.metrics = finish_metrics(acc, max_u, samples ? double(saturated) / samples : 0.0, su.limits, false);
      return r;
    }
  }
  record(nsteps, h * static_cast<double>(nsteps), xf0);
  SimResult r;
  r.t_end = h * static_cast<double>(nsteps);
  r.steps = nsteps;
  r.metrics = finish_metrics(acc, max_u, samples ? double(saturated) / samples : 0.0, su.limits, true);
  return r;
}

}  // namespace

void check_setup(const SimulationSetup& su) {
  if (!su.plant || !su.road || !su.controller)
    throw ConfigError("simulate: plant, road and controller must all be given");
  if (auto e = su.sim.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.limits.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensor.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensors.validate(su.sim.control_period); !e.empty()) throw ConfigError(e);
  if (su.road->duration() + 1e-9 < su.sim.dt * static_cast<double>(su.sim.steps()))
    throw ConfigError("simulate: road covers " + std::to_string(su.road->duration()) +
                      " s, the run needs " + std::to_string(su.sim.duration) + " s");
}

SimResult simulate(const SimulationSetup& su, Trace* trace) {
  check_setup(su);
  const long n = su.sim.steps();
  // The road on the RK4 stage grid (t, t + h/2, t + h for every step).
  const RoadSampler xf(*su.road, 0.5 * su.sim.dt);
  if (trace) trace->rows.reserve(static_cast<std::size_t>(n / su.sim.trace_decimation + 2));
  return su.controller->uses_actuator() ? run<true>(su, xf, trace) : run<false>(su, xf, trace);
}

}  // namespace raisc
