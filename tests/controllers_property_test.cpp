// Properties every controller must have (one test, every implementation):
// a finite state on ISO classes A, B, C, bit-for-bit reproducibility under
// a seed, and out-of-range gains rejected with the key and the range.
#include <catch2/catch.hpp>

#include "core/scenario/yaml_config.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
const std::vector<std::string> kDesigns = {"passive", "hosm", "ihosm", "ann", "skyhook", "lqr"};
}

TEST_CASE("every controller keeps the state finite on A, B, C and repeats bit for bit", "[controllers]") {
  for (const auto& type : kDesigns) {
    for (const char* road : {"A", "B", "C"}) {
      ScenarioConfig cfg;
      cfg.controller.type = type;
      cfg.road.road_class = road;
      cfg.simulation.duration = 4.0;
      cfg.simulation.seed = 5;
      cfg.sensor.stroke_noise = 1e-4;  // exercise the noise stream too
      const ScenarioRun a = run_scenario(cfg);
      const ScenarioRun b = run_scenario(cfg);
      INFO(type << " on " << road << ": " << a.result.message);
      CHECK(a.result.status == SimStatus::ok);
      CHECK(std::isfinite(a.result.metrics.rms_body_acc));
      CHECK(a.result.metrics.max_abs_command <= cfg.actuator.max_valve_opening);
      CHECK(metrics_csv_row(cfg, a) == metrics_csv_row(cfg, b));
    }
  }
}

TEST_CASE("every tuned gain is range-checked by key", "[controllers]") {
  for (const auto& type : kDesigns) {
    ScenarioConfig cfg;
    ConfigSources src;
    apply_value("controller.type", YAML::Node(type), {"test", 0, 0}, cfg, src);
    const auto ranges = cfg.controller.gain_ranges();
    if (type == "passive") {
      CHECK(ranges.empty());
      continue;
    }
    REQUIRE_FALSE(ranges.empty());
    CHECK(cfg.validate().empty());  // the defaults are inside their ranges
    for (const auto& r : ranges) {
      ScenarioConfig bad = cfg;
      ConfigSources s2;
      apply_value("controller." + r.key, YAML::Node(r.hi + 1.0 + std::abs(r.hi)), {"test", 0, 0}, bad, s2);
      INFO(type << "." << r.key);
      CHECK_THAT(bad.validate(), Catch::Contains("controller." + r.key) && Catch::Contains("must be in ["));
    }
  }
}
