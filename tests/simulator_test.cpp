// The closed loop: zero-order hold, divergence as a typed result,
// determinism, trace, settling window, constraints.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/control/fixed_command.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
struct NanController final : ScalarController {
  std::string name() const override { return "nan"; }
  double command(const LawInput<double>&, double t, double) const override {
    return t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  }
};
}  // namespace

TEST_CASE("a diverging run is a result with a status and finite metrics", "[sim]") {
  ScenarioConfig cfg;
  cfg.controller.type = "constant";
  cfg.simulation.dt = 0.01;  // RK4 unstable on the hydraulic mode (~360 rad/s)
  cfg.simulation.control_period = 0.01;
  cfg.simulation.duration = 20.0;
  const ScenarioRun run = run_scenario(cfg);
  CHECK(run.result.status == SimStatus::diverged);
  CHECK_THAT(run.result.message, Catch::StartsWith("diverged at t = "));
  CHECK(run.result.t_end < 20.0);
  CHECK_FALSE(run.result.metrics.constraints_ok);
  CHECK(std::isfinite(run.result.metrics.rms_body_acc));
  CHECK(std::isfinite(run.result.metrics.max_abs_force));
  CHECK(metrics_csv_row(cfg, run).find("nan") == std::string::npos);
}

TEST_CASE("a non-finite command ends the run as diverged", "[sim]") {
  const QuarterCar plant{VehicleParams{}, ActuatorParams{}};
  RoadConfig rc;
  const RoadSignal road = make_road(rc, 2.0, 1);
  NanController ctrl;
  SimulationSetup su;
  su.plant = &plant;
  su.road = &road;
  su.controller = &ctrl;
  su.sim.duration = 2.0;
  const SimResult r = simulate(su);
  CHECK(r.status == SimStatus::diverged);
  CHECK_THAT(r.message, Catch::Contains("non-finite command"));
}

TEST_CASE("the controller is sampled at its own period", "[sim]") {
  const QuarterCar plant{VehicleParams{}, ActuatorParams{}};
  RoadConfig rc;
  const RoadSignal road = make_road(rc, 1.0, 1);
  SimulationSetup su;
  su.plant = &plant;
  su.road = &road;
  su.sim.duration = 1.0;
  su.sim.dt = 1e-4;
  su.sim.control_period = 1e-3;
  su.sim.settle_time = 0.0;
  // Observe the state through a controller that counts its calls.
  struct Probe final : ScalarController {
    mutable long calls = 0;
    std::string name() const override { return "probe"; }
    double command(const LawInput<double>&, double, double dt) const override {
      CHECK(dt == 1e-3);
      ++calls;
      return 0.0;
    }
  } probe;
  su.controller = &probe;
  simulate(su);
  CHECK(probe.calls == 1000);
}

TEST_CASE("same seed, same bytes, different seed, different road", "[sim]") {
  ScenarioConfig cfg;
  cfg.simulation.duration = 3.0;
  cfg.sensor.stroke_noise = 1e-3;
  cfg.controller.type = "constant";
  cfg.controller.constant.valve_command = 1e-7;
  const auto a = run_scenario(cfg), b = run_scenario(cfg);
  CHECK(metrics_csv_row(cfg, a) == metrics_csv_row(cfg, b));
  cfg.simulation.seed = 2;
  const auto c = run_scenario(cfg);
  CHECK(c.result.metrics.rms_body_acc != a.result.metrics.rms_body_acc);
}

TEST_CASE("trace has every column and respects the decimation", "[sim]") {
  ScenarioConfig cfg;
  cfg.simulation.duration = 1.0;
  cfg.simulation.trace_decimation = 100;
  cfg.simulation.settle_time = 0.0;
  Trace tr;
  run_scenario(cfg, &tr);
  CHECK(tr.rows.size() == 101);
  CHECK(tr.rows[1].t == Approx(0.01));
  std::ostringstream os;
  tr.write_csv(os);
  CHECK_THAT(os.str(), Catch::StartsWith("t_s,road_m,true_class,xb_m"));
  CHECK(tr.rows[50].road_class == 'B');
}

TEST_CASE("passive car: actuator absent, constraints evaluated", "[sim]") {
  ScenarioConfig cfg;
  cfg.road.road_class = "A";
  const auto r = run_scenario(cfg);
  CHECK(r.result.metrics.max_abs_force == 0.0);
  CHECK(r.result.metrics.constraints_ok);
  cfg.road.road_class = "H";  // very rough: the tyre leaves the ground (S_c >= 1)
  const auto h = run_scenario(cfg);
  CHECK(h.result.metrics.max_tire_load_ratio >= 1.0);
  CHECK_FALSE(h.result.metrics.constraints_ok);
}

TEST_CASE("road too short for the run is rejected", "[sim]") {
  const QuarterCar plant{VehicleParams{}, ActuatorParams{}};
  RoadConfig rc;
  const RoadSignal road = make_road(rc, 1.0, 1);
  const auto ctrl = make_passive_controller();
  SimulationSetup su;
  su.plant = &plant;
  su.road = &road;
  su.controller = ctrl.get();
  su.sim.duration = 5.0;
  CHECK_THROWS_AS(simulate(su), ConfigError);
}
