// The accuracy contract of the closed loop (docs/architecture.md "The
// loop's accuracy"): with true states, every registered design and the
// passive car, on classes A, B and C for 10 s with fixed seeds, every metric
// of a run at the default step dt is within 1e-3 (relative) of the same run
// at dt/8, and the runs at dt/8 and dt/16 agree to 1e-4 (the reference has
// converged). The controller keeps its own period: only the plant's RK4
// step is refined.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"

#include "core/control/controller_registry.hpp"

using namespace raisc;

namespace {

ScenarioConfig accuracy_case(const std::string& controller, const std::string& road_class, double dt_divisor) {
  ScenarioConfig c;
  c.controller.type = controller;
  c.road.road_class = road_class;
  c.simulation.duration = 10.0;
  c.simulation.seed = 7;
  c.simulation.dt = SimulationParams{}.dt / dt_divisor;
  // A design of the whole car (car_lqr) runs on the full car.
  if (controller_kind(controller).whole_car) c.vehicle.layout = VehicleLayout::full;
  if (controller == "raisc") {
    c.controller.raisc.database = std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml";
    c.controller.raisc.classifier = std::string(RAISC_SOURCE_DIR) + "/results/paper/classifier_iso_psd.yaml";
  }
  return c;
}

/// |a - b| / max(|b|, floor): floor keeps a metric that is zero (the passive
/// car's force) from dividing by zero; 1e-12 of its unit is far below any
/// figure a table reports.
double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-12); }

}  // namespace

TEST_CASE("loop accuracy: every metric at dt within 1e-3 of dt/8, and dt/8 within 1e-4 of dt/16", "[accuracy]") {
  const std::vector<double> divisors = {1.0, 8.0, 16.0};
  std::vector<ScenarioConfig> cfgs;
  for (const std::string& controller : controller_types())
    for (const std::string rc : {"A", "B", "C"})
      for (double d : divisors) cfgs.push_back(accuracy_case(controller, rc, d));
  std::vector<std::unique_ptr<PreparedRun>> runs;
  for (const auto& c : cfgs) runs.push_back(prepare_run(c));
  run_prepared(runs);  // in lanes: runs of one design and one step share groups

  // The contract as written: where the reference has converged (dt/8 and
  // dt/16 agree to 1e-4), the run at dt is within 1e-3 of it. HOSM-NSTSM's
  // loop (and RAISC's, the same law) is sensitive beyond the step's error: a
  // 1e-12 m change of the initial stroke moves its class-C metrics by far more
  // than 1e-3 (checked below), so its reference does not converge pointwise;
  // every other design's does, for every metric.
  const std::vector<std::string> sensitive = {"hosm", "raisc"};
  double worst_dt = 0.0, worst_ref = 0.0;
  int held = 0, unconverged = 0;
  for (std::size_t i = 0; i < cfgs.size(); i += divisors.size()) {
    const SimResult& coarse = runs[i]->run.result;
    const SimResult& fine = runs[i + 1]->run.result;
    const SimResult& finer = runs[i + 2]->run.result;
    const std::string& type = cfgs[i].controller.type;
    INFO(type << " on class " << cfgs[i].road.road_class << ": " << coarse.message);
    REQUIRE(coarse.status == SimStatus::ok);
    REQUIRE(fine.status == SimStatus::ok);
    REQUIRE(finer.status == SimStatus::ok);
    const bool may_not_converge = std::find(sensitive.begin(), sensitive.end(), type) != sensitive.end();
    for (const MetricColumn& m : metric_columns()) {
      const double a = m.get(coarse.metrics), b = m.get(fine.metrics), c = m.get(finer.metrics);
      INFO(m.name << ": dt " << a << ", dt/8 " << b << ", dt/16 " << c);
      if (relative(b, c) > 1e-4) {
        CHECK(may_not_converge);
        ++unconverged;
        continue;
      }
      CHECK(relative(a, b) <= 1e-3);
      ++held;
      worst_dt = std::max(worst_dt, relative(a, b));
      worst_ref = std::max(worst_ref, relative(b, c));
    }
    if (!may_not_converge) CHECK(coarse.metrics.constraints_ok == fine.metrics.constraints_ok);
  }
  WARN("converged references: " << held << " metrics, worst dt against dt/8 " << worst_dt << ", worst dt/8 against dt/16 "
                                 << worst_ref << "; not converged (HOSM-NSTSM, RAISC): " << unconverged);
}

TEST_CASE("loop accuracy: HOSM-NSTSM's class-C run moves by more than 1e-3 for a 1e-12 m initial stroke", "[accuracy]") {
  ScenarioConfig c = accuracy_case("hosm", "C", 1.0);
  const Metrics a = run_scenario(c).result.metrics;
  c.simulation.initial_stroke = 1e-12;
  const Metrics b = run_scenario(c).result.metrics;
  double most = 0.0;
  for (const MetricColumn& m : metric_columns()) most = std::max(most, relative(m.get(b), m.get(a)));
  INFO("largest relative change of a metric: " << most);
  CHECK(most > 1e-3);
}
