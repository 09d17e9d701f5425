#include "core/scenario/run_scenario.hpp"

#include <cmath>

#include "core/config/work_limits.hpp"

#include <iomanip>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/road/road_config.hpp"
#include "core/io/csv_row.hpp"
#include "core/control/controller_registry.hpp"
#include "core/scenario/controller_data.hpp"
#include "core/scenario/closed_loop.hpp"
#include "core/scenario/metric_columns.hpp"

namespace raisc {

std::uint64_t road_seed_of(std::uint64_t seed) { return derive_seed(seed, "road"); }
std::uint64_t sensor_seed_of(std::uint64_t seed) { return derive_seed(seed, "sensor"); }

double road_lead(const ScenarioConfig& cfg) {
  if (cfg.vehicle.layout == VehicleLayout::quarter) return 0.0;
  return cfg.vehicle.car.lead_time(cfg.vehicle.layout, 0, cfg.road.speed());
}

std::shared_ptr<const RoadSignal> scenario_road(const ScenarioConfig& cfg) {
  return std::make_shared<const RoadSignal>(
      make_road(cfg.road, cfg.simulation.duration + road_lead(cfg) + cfg.preview.reach(cfg.road.speed()),
                road_seed_of(cfg.simulation.seed)));
}

namespace {
/// A half or full car's plant, right track and corners (prepare_run).
void prepare_car(const ScenarioConfig& cfg, const DesignModel& model, PreparedRun& p) {
  const VehicleLayout l = cfg.vehicle.layout;
  SimulationSetup& su = p.setup;
  if (l == VehicleLayout::half) p.half_car = std::make_unique<CarModel<2>>(cfg.vehicle, cfg.actuator);
  else p.full_car = std::make_unique<CarModel<4>>(cfg.vehicle, cfg.actuator);
  su.half_car = p.half_car.get();
  su.full_car = p.full_car.get();
  const RoadSignal* right = p.road.get();
  if (l == VehicleLayout::full && cfg.road.track_coherence == "independent") {
    p.right_road =
        std::make_shared<const RoadSignal>(make_road(cfg.road, cfg.simulation.duration + road_lead(cfg), p.run.road_seed, 1));
    right = p.right_road.get();
  }
  // Each axle's controller is designed on its corners' quarter car (the
  // design model's, VehicleParams::corner_car).
  // A design of the whole car is built once on the vehicle and runs at
  // every corner.
  const int rear = corner_count(l) / 2;
  DesignModel front_model{model.vehicle.corner_car(0), model.actuator, model.speed};
  DesignModel rear_model{model.vehicle.corner_car(rear), model.actuator, model.speed};
  if (controller_kind(cfg.controller.type).whole_car) {
    p.controller = make_scenario_controller(cfg.controller, model);
  } else {
    p.controller = make_scenario_controller(cfg.controller, front_model);
    p.rear_controller = make_scenario_controller(cfg.controller, rear_model);
  }
  for (int i = 0; i < corner_count(l); ++i) {
    CornerSetup c;
    const bool front = CarParams::is_front(l, i);
    const bool left = l != VehicleLayout::full || i % 2 == 0;
    c.road = left ? p.road.get() : right;
    c.lead = cfg.vehicle.car.lead_time(l, i, cfg.road.speed());
    c.controller = front || !p.rear_controller ? p.controller.get() : p.rear_controller.get();
    c.estimator_model = (front ? front_model : rear_model).vehicle;
    c.sensor_seed = derive_seed(p.run.sensor_seed, "corner", static_cast<std::uint64_t>(i));
    su.corners.push_back(std::move(c));
  }
}
}  // namespace

std::unique_ptr<PreparedRun> prepare_run(const ScenarioConfig& cfg, const std::optional<DesignModel>& design,
                                         std::shared_ptr<const RoadSignal> road) {
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  auto p = std::make_unique<PreparedRun>();
  p->run.road_seed = road_seed_of(cfg.simulation.seed);
  p->run.sensor_seed = sensor_seed_of(cfg.simulation.seed);
  p->road = road ? std::move(road) : scenario_road(cfg);
  DesignModel model = design ? *design : DesignModel{cfg.vehicle, cfg.actuator};
  model.speed = cfg.road.speed();
  model.preview_points = cfg.preview_points();
  model.preview_lead = cfg.preview.lead_points(cfg.simulation.control_period);
  model.control_period = cfg.simulation.control_period;
  SimulationSetup& su = p->setup;
  if (cfg.vehicle.layout == VehicleLayout::quarter) {
    p->plant = std::make_unique<QuarterCar>(cfg.vehicle, cfg.actuator);
    p->controller = make_scenario_controller(cfg.controller, model);
    su.plant = p->plant.get();
    su.road = p->road.get();
    su.controller = p->controller.get();
  } else {
    prepare_car(cfg, model, *p);
  }
  su.sensor = cfg.sensor;
  su.sensors = cfg.sensors;
  su.estimator_model = model.vehicle;
  su.estimator_actuator = model.actuator;
  su.estimator_road = cfg.road;
  su.sensor_seed = p->run.sensor_seed;
  su.sim = cfg.simulation;
  su.limits = cfg.limits;
  su.preview = cfg.preview;
  su.preview_points = cfg.preview_points();
  su.speed = cfg.road.speed();
  su.preview_seed = derive_seed(p->run.sensor_seed, "preview");
  return p;
}

void run_prepared(std::vector<std::unique_ptr<PreparedRun>>& runs) {
  std::vector<SimulationSetup> setups;
  setups.reserve(runs.size());
  for (const auto& r : runs) setups.push_back(r->setup);
  std::vector<SimResult> results = simulate_lanes(setups);
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i]->run.result = std::move(results[i]);
}

ScenarioRun run_scenario(const ScenarioConfig& cfg, Trace* trace, const std::optional<DesignModel>& design,
                         const StepObserver& observer) {
  if (auto e = cfg.validate(); !e.empty()) throw ConfigError(e);
  if (trace)
    check_work_limit("trace rows (simulation.duration / simulation.dt / simulation.trace_decimation)",
                     std::floor(cfg.simulation.duration / cfg.simulation.dt / cfg.simulation.trace_decimation),
                     kMaxTraceRows, 150);
  auto p = prepare_run(cfg, design);
  p->setup.on_step = observer;
  p->run.result = simulate(p->setup, trace);
  return p->run;
}

std::string road_label(const RoadConfig& road) {
  if (road.type == "iso") return road.road_class;
  if (road.type == "profile") return "profile";
  if (road.type == "flat") return "flat";
  std::string s;
  for (const auto& seg : road.sequence) s += (s.empty() ? "" : "-") + seg.road_class;
  return s;
}

std::string metrics_csv_header(VehicleLayout l) {
  return "controller,road,speed_kmh,duration_s,dt_s,seed,road_seed,status," + metric_columns_header(l) + ",message";
}

std::string metrics_csv_row(const ScenarioConfig& cfg, const ScenarioRun& run) {
  CsvRow r(9);
  r << cfg.controller.type << road_label(cfg.road) << cfg.road.speed_kmh << cfg.simulation.duration << cfg.simulation.dt
    << seed_text(cfg.simulation.seed) << seed_text(run.road_seed) << to_string(run.result.status);
  return r.str() + "," + metric_columns_row(run.result.metrics, cfg.vehicle.layout) + "," + csv_field(run.result.message);
}

}  // namespace raisc
