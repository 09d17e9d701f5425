#include "core/scenario/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/estimation/estimator.hpp"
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

namespace {

struct Accumulator {
  double n = 0, acc2 = 0, wk2 = 0, stroke2 = 0, force2 = 0, tlr2 = 0, wacc2 = 0;
  double max_stroke = 0, max_force = 0, max_tlr = 0;

  Metrics finish(double max_u, double sat, const ConstraintLimits& lim, bool ok) const {
    Metrics m;
    const double k = n > 0 ? 1.0 / n : 0.0;
    m.rms_body_acc = std::sqrt(acc2 * k);
    m.rms_body_acc_wk = std::sqrt(wk2 * k);
    m.rms_stroke = std::sqrt(stroke2 * k);
    m.rms_force = std::sqrt(force2 * k);
    m.rms_tire_load_ratio = std::sqrt(tlr2 * k);
    m.rms_wheel_acc = std::sqrt(wacc2 * k);
    m.max_abs_stroke = max_stroke;
    m.max_abs_force = max_force;
    m.max_tire_load_ratio = max_tlr;
    m.max_abs_command = max_u;
    m.command_saturation = sat;
    m.constraints_ok = ok && max_stroke <= lim.max_stroke && max_force <= lim.max_force &&
                       max_tlr < lim.max_tire_load_ratio;
    return m;
  }
};

}  // namespace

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
  const bool noisy = !su.sensor.noiseless();
  // A realistic suite: the sensors' own state and the estimator, per run.
  std::unique_ptr<SensorBank> bank;
  std::unique_ptr<Estimator> estimator;
  if (kActuator && !su.sensors.ideal()) {
    bank = std::make_unique<SensorBank>(su.sensors, sp.control_period, plant.actuator().piston_area, su.sensor_seed);
    estimator = make_estimator(su.sensors, su.estimator_model, su.estimator_road, sp.control_period);
  }

  PlantState s;
  s.xb = xf(0) + sp.initial_stroke;
  s.xw = xf(0);
  ControllerState cs;
  ctrl.reset(cs);
  Rng noise(su.sensor_seed);
  WkFilter wk(1.0 / h);
  Accumulator acc;
  double u = 0.0, max_u = 0.0;
  long samples = 0, saturated = 0;

  auto record = [&](long n, double t) {
    const double xfn = xf(2 * n);
    const double ab = plant.body_acc(s);
    const double wab = wk.step(ab);
    if (su.on_step) su.on_step(t, ab, plant.wheel_acc(s, xfn), su.road->label_at(t));
    if (n >= settle_step) {
      const double d = s.stroke();
      const double tlr = plant.tire_load_ratio(s, xfn);
      const double aw = plant.wheel_acc(s, xfn);
      acc.n += 1.0;
      acc.acc2 += ab * ab;
      acc.wk2 += wab * wab;
      acc.stroke2 += d * d;
      acc.force2 += s.fa * s.fa;
      acc.tlr2 += tlr * tlr;
      acc.wacc2 += aw * aw;
      acc.max_stroke = std::max(acc.max_stroke, std::abs(d));
      acc.max_force = std::max(acc.max_force, std::abs(s.fa));
      acc.max_tlr = std::max(acc.max_tlr, tlr);
    }
    if (trace && n % decim == 0) {
      trace->rows.push_back({t, xfn, s.xb, s.vb, s.xw, s.vw, s.fa, s.stroke(), ab,
                             plant.wheel_acc(s, xfn), u, plant.tire_load_ratio(s, xfn),
                             su.road->label_at(t), ctrl.mode(cs)});
    }
  };

  for (long n = 0; n < nsteps; ++n) {
    const double t = h * static_cast<double>(n);
    if (n % every == 0) {
      if constexpr (kActuator) {
        Measurement m = measure_plant(plant, s, xf(2 * n), t);
        if (estimator) m = estimator->update(bank->sample(m));  // the controller sees estimates only
        else if (noisy) m = su.sensor.measure(m, noise);
        const double raw = ctrl.command(m, sp.control_period, cs);
        u = std::isfinite(raw) ? std::clamp(raw, -umax, umax) : 0.0;
        if (!std::isfinite(raw)) {
          SimResult r;
          r.status = SimStatus::diverged;
          std::ostringstream os;
          os << "diverged at t = " << t << " s: controller " << ctrl.name()
             << " returned a non-finite command";
          r.message = os.str();
          r.t_end = t;
          r.steps = n;
          r.metrics = acc.finish(max_u, samples ? double(saturated) / samples : 0.0, su.limits, false);
          return r;
        }
        ++samples;
        if (std::abs(u) >= umax) ++saturated;
        max_u = std::max(max_u, std::abs(u));
      }
    }
    record(n, t);
    plant.rk4_step<kActuator>(s, xf(2 * n), xf(2 * n + 1), xf(2 * n + 2), u, h);
    if (!s.finite() || std::abs(s.xb) > 1e3 || std::abs(s.xw) > 1e3 || std::abs(s.fa) > 1e9) {
      SimResult r;
      r.status = SimStatus::diverged;
      std::ostringstream os;
      os << "diverged at t = " << h * static_cast<double>(n + 1) << " s: plant state "
         << (s.finite() ? "ran away" : "became non-finite") << " (controller " << ctrl.name()
         << ", dt = " << h << " s)";
      r.message = os.str();
      r.t_end = h * static_cast<double>(n + 1);
      r.steps = n + 1;
      r.metrics = acc.finish(max_u, samples ? double(saturated) / samples : 0.0, su.limits, false);
      return r;
    }
  }
  record(nsteps, h * static_cast<double>(nsteps));
  SimResult r;
  r.t_end = h * static_cast<double>(nsteps);
  r.steps = nsteps;
  r.metrics = acc.finish(max_u, samples ? double(saturated) / samples : 0.0, su.limits, true);
  return r;
}

}  // namespace

SimResult simulate(const SimulationSetup& su, Trace* trace) {
  if (!su.plant || !su.road || !su.controller)
    throw ConfigError("simulate: plant, road and controller must all be given");
  if (auto e = su.sim.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.limits.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensor.validate(); !e.empty()) throw ConfigError(e);
  if (auto e = su.sensors.validate(su.sim.control_period); !e.empty()) throw ConfigError(e);
  const long n = su.sim.steps();
  if (su.road->duration() + 1e-9 < su.sim.dt * static_cast<double>(n))
    throw ConfigError("simulate: road covers " + std::to_string(su.road->duration()) +
                      " s, the run needs " + std::to_string(su.sim.duration) + " s");
  // The road on the RK4 stage grid (t, t + h/2, t + h for every step).
  const RoadSampler xf(*su.road, 0.5 * su.sim.dt);
  if (trace) trace->rows.reserve(static_cast<std::size_t>(n / su.sim.trace_decimation + 2));
  return su.controller->uses_actuator() ? run<true>(su, xf, trace) : run<false>(su, xf, trace);
}

}  // namespace raisc
