#include "core/scenario/scenario_config.hpp"

#include <initializer_list>

#include <algorithm>
#include <tuple>

#include "core/control/controller_registry.hpp"
#include "core/estimation/estimator.hpp"
#include "core/road/iso8608.hpp"

#include "core/config/config_error.hpp"

namespace raisc {
namespace {

void describe_road_sequence(FieldRegistry& r, std::vector<RoadSegment>& seq) {
  Field f;
  f.path = "road.sequence";
  f.type = "list";
  f.unit = "";
  f.doc = "segments [{class: A..H, duration: s}, ...] for road.type sequence";
  f.set = [&seq](const YAML::Node& n) {
    if (!n.IsSequence()) throw ConfigError("expected a list of {class, duration} segments");
    std::vector<RoadSegment> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node item = n[i];
      const std::string where = "item " + std::to_string(i + 1) + " (line " +
                                std::to_string(item.Mark().line + 1) + ")";
      if (!item.IsMap()) throw ConfigError(where + ": expected {class: A..H, duration: s}");
      RoadSegment s;
      bool has_class = false, has_duration = false;
      for (const auto& kv : item) {
        const std::string k = kv.first.as<std::string>();
        if (k == "class") {
          s.road_class = kv.second.as<std::string>();
          has_class = true;
        } else if (k == "duration") {
          try {
            s.duration = kv.second.as<double>();
          } catch (const YAML::Exception&) {
            throw ConfigError(where + ": duration must be a number of seconds");
          }
          has_duration = true;
        } else {
          throw ConfigError(where + ": unknown key '" + k + "' (a segment has class and duration)");
        }
      }
      if (!has_class || !has_duration)
        throw ConfigError(where + ": a segment needs both class and duration");
      out.push_back(s);
    }
    seq = std::move(out);
  };
  f.get = [&seq] {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& s : seq) {
      YAML::Node m;
      m["class"] = s.road_class;
      m["duration"] = s.duration;
      n.push_back(m);
    }
    return n;
  };
  r.add(std::move(f));
}

}  // namespace

int ScenarioConfig::preview_points() const { return preview.points(road.speed(), simulation.control_period); }

FieldRegistry ScenarioConfig::registry() {
  FieldRegistry r;
  vehicle.describe(r);
  actuator.describe(r);

  RoadConfig& rd = road;
  r.text("road.type", rd.type, "road kind", {"iso", "sequence", "profile", "flat"});
  r.text("road.class", rd.road_class, "ISO 8608 class A..H for road.type iso");
  r.number("road.speed_kmh", rd.speed_kmh, "km/h", "vehicle speed v");
  r.number("road.waviness", rd.waviness, "-", "W, ISO 8608 waviness (eq 3)");
  r.number("road.f_min", rd.f_min, "Hz", "f1, lower edge of the harmonic band (eq 5)");
  r.number("road.f_max", rd.f_max, "Hz", "f2, upper edge of the harmonic band (eq 5)");
  r.integer("road.harmonics", rd.harmonics, "-", "M, number of harmonics (eq 5)");
  r.number("road.sample_rate", rd.sample_rate, "Hz", "rate of the precomputed road table");
  describe_road_sequence(r, rd.sequence);
  r.number("road.blend_time", rd.blend_time, "s", "cross-fade between sequence segments");
  r.text("road.profile", rd.profile, "CSV file (distance m, elevation m) for road.type profile");
  if (vehicle.layout == VehicleLayout::full)
    r.text("road.track_coherence", rd.track_coherence,
           "the full car's left and right tracks: identical, or independent realisations", {"identical", "independent"});

  SimulationParams& s = simulation;
  r.number("simulation.duration", s.duration, "s", "simulated time");
  r.number("simulation.dt", s.dt, "s", "RK4 step of the plant");
  r.number("simulation.control_period", s.control_period, "s", "controller sample period (multiple of dt)");
  r.number("simulation.settle_time", s.settle_time, "s", "initial time excluded from metrics");
  r.seed("simulation.seed", s.seed, "run seed (road and sensor seeds derive from it)");
  r.number("simulation.initial_stroke", s.initial_stroke, "m", "x_b - x_w at t = 0");
  r.integer("simulation.trace_decimation", s.trace_decimation, "-", "keep every n-th step in a trace");

  controller.describe(r);

  sensor.describe(r);

  SensorSuite& ss = sensors;
  r.text("sensors.suite", ss.suite, "ideal: the controller reads the true states (plus sensor.*); realistic: the channels below and the estimator",
         {"ideal", "realistic"});
  r.text("sensors.estimator", ss.estimator, "with suite realistic: how the controller's inputs are estimated",
         estimator_names());
  for (auto [name, c, unit] : {std::tuple<const char*, SensorChannel*, const char*>{"body_acc", &ss.body_acc, "m/s^2"},
                               {"wheel_acc", &ss.wheel_acc, "m/s^2"},
                               {"stroke", &ss.stroke, "m"},
                               {"load_pressure", &ss.load_pressure, "Pa"}}) {
    const std::string p = std::string("sensors.") + name + ".";
    r.flag(p + "fitted", c->fitted, std::string("the car carries the ") + name + " sensor");
    r.number(p + "noise", c->noise, unit, "white noise standard deviation per sensor sample");
    r.number(p + "bias", c->bias, unit, "constant offset");
    r.number(p + "bandwidth_hz", c->bandwidth_hz, "Hz", "first-order low-pass corner (0: none)");
    r.number(p + "quantisation", c->quantisation, unit, "resolution step (0: none)");
    r.number(p + "sample_rate_hz", c->sample_rate_hz, "Hz", "the sensor's own sample rate (0: the controller rate)");
    r.number(p + "delay_s", c->delay_s, "s", "transport delay");
  }
  r.number("sensors.kalman.road_intensity_scale", ss.kalman.road_intensity_scale, "-",
           "multiplies the ISO 8608 road-velocity intensity the Kalman filter assumes");
  r.text("sensors.kalman.road_class", ss.kalman.road_class, "ISO class the filter's process noise assumes (empty: road.class)",
         [] {
           std::vector<std::string> v = {""};
           for (const auto& c : RoadClass::names()) v.push_back(c);
           return v;
         }());
  r.number("sensors.kalman.bias_intensity", ss.kalman.bias_intensity, "(m/s^2)^2/s",
           "random walk of the filter's accelerometer offset states (0: no offset states)");
  r.number("sensors.kalman.force_bias_intensity", ss.kalman.force_bias_intensity, "N^2/s",
           "random walk of the filter's load-pressure offset state, in force (0: no offset state)");
  r.number("sensors.kalman.force_intensity", ss.kalman.force_intensity, "N^2/s",
           "white noise on the filter's actuator-force derivative beyond eq (6)'s model");
  r.integer("sensors.levant.order", ss.levant.order, "-", "order n of Levant's differentiator (2..5)");
  r.number("sensors.levant.lipschitz", ss.levant.lipschitz, "m/s^(n+1)", "L, bound on the (n+1)-th stroke derivative");

  ConstraintLimits& l = limits;
  r.number("limits.max_stroke", l.max_stroke, "m", "|x_b - x_w| limit (Sect 2)");
  r.number("limits.max_force", l.max_force, "N", "|F_a| limit (Sect 2)");
  r.number("limits.max_tire_load_ratio", l.max_tire_load_ratio, "-", "S_c limit, S_c < value (Sect 2)");
  preview.describe(r);
  return r;
}

std::string ScenarioConfig::validate() const {
  for (auto e : {vehicle.validate(), actuator.validate(), road.validate(), simulation.validate(),
                 controller.validate(), sensor.validate(), limits.validate(), preview.validate()})
    if (!e.empty()) return e;
  if (preview.on()) {
    if (auto e = check_preview(preview, road.speed(), simulation.control_period); !e.empty()) return e;
    const ControllerKind* k = find_controller_kind(controller.type);
    if (k && !k->preview) {
      std::string can;
      for (const auto& d : controller_kinds())
        if (d.preview) can += (can.empty() ? "" : ", ") + d.name;
      return preview.horizon_given() + ": controller " + controller.type +
             " cannot use road preview (designs that can: " + can + "; preview.horizon_s: 0 turns it off)";
    }
    if (vehicle.layout != VehicleLayout::quarter)
      return preview.horizon_given() + ": road preview runs on the quarter car only so far (vehicle.layout = " +
             to_string(vehicle.layout) + ", docs/preview.md)";
  }
  if (auto e = sensors.validate(simulation.control_period); !e.empty()) return e;
  if (!find_estimator_kind(sensors.estimator)) {
    return "sensors.estimator = " + sensors.estimator + ": must be one of " + joined(estimator_names());
  }
  if (!sensors.ideal()) {
    if (!sensor.noiseless())
      return "sensors.suite = realistic: the legacy sensor.*_noise keys add noise to true states and apply to suite "
             "ideal only; give the noise per channel (sensors.stroke.noise, ...)";
    const auto have = estimator_provides(sensors);
    for (const auto& need : controller.needs())
      if (std::find(have.begin(), have.end(), need) == have.end())
        return "sensors.estimator = " + sensors.estimator + ": controller " + controller.type + " needs " + need +
               ", which " + sensors.estimator + " cannot provide from the fitted sensors" +
               (sensors.estimator == "kalman" ? " (fit the stroke or an accelerometer; the force needs load_pressure or an accelerometer)"
                                              : " (use sensors.estimator: kalman)");
  }
  return {};
}

}  // namespace raisc
