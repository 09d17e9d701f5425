// The hybrid skyhook-groundhook design: its two ends are skyhook and
// groundhook, it trades comfort for road holding along alpha, its gains are
// range-checked with the rule in the message.
#include <catch2/catch.hpp>

#include "core/config/config_error.hpp"
#include "core/control/hybrid_hook.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
Metrics run(const std::string& type, const ControllerConfig& c) {
  ScenarioConfig cfg;
  cfg.controller = c;
  cfg.controller.type = type;
  cfg.road.road_class = "B";
  cfg.simulation.duration = 6.0;
  const ScenarioRun r = run_scenario(cfg);
  REQUIRE(r.result.status == SimStatus::ok);
  return r.result.metrics;
}
}  // namespace

TEST_CASE("hybrid with alpha = 1 is skyhook with c_sky = G", "[hybrid]") {
  ControllerConfig c;
  c.hybrid.gain = 2500.0;
  c.hybrid.alpha = 1.0;
  c.skyhook.c_sky = 2500.0;
  c.skyhook.c_ground = 0.0;
  const Metrics h = run("hybrid", c), s = run("skyhook", c);
  CHECK(h.rms_body_acc == Approx(s.rms_body_acc).epsilon(1e-12));
  CHECK(h.rms_tire_load_ratio == Approx(s.rms_tire_load_ratio).epsilon(1e-12));
}

TEST_CASE("hybrid: groundhook holds the road better, skyhook rides better", "[hybrid]") {
  ControllerConfig c;
  c.hybrid.gain = 3000.0;
  c.hybrid.alpha = 1.0;
  const Metrics sky = run("hybrid", c);
  c.hybrid.alpha = 0.0;
  const Metrics ground = run("hybrid", c);
  const Metrics passive = run("passive", c);
  INFO("sky " << sky.rms_body_acc << " m/s^2, S_c " << sky.rms_tire_load_ratio << "; ground " << ground.rms_body_acc
              << ", " << ground.rms_tire_load_ratio << "; passive " << passive.rms_body_acc << ", "
              << passive.rms_tire_load_ratio);
  CHECK(sky.rms_body_acc < ground.rms_body_acc);
  CHECK(sky.rms_body_acc < passive.rms_body_acc);
  CHECK(ground.rms_tire_load_ratio < sky.rms_tire_load_ratio);
  CHECK(ground.rms_tire_load_ratio < passive.rms_tire_load_ratio);
}

TEST_CASE("hybrid: gains outside their ranges are rejected with the range", "[hybrid]") {
  HybridHookParams p;
  p.alpha = 1.5;
  CHECK_THAT(p.validate(), Catch::Contains("controller.alpha = 1.5") && Catch::Contains("[0, 1]"));
  p = HybridHookParams{};
  p.gain = -1.0;
  CHECK_THROWS_AS(make_hybrid_hook_controller(p, ActuatorParams{}), ConfigError);
  CHECK(HybridHookParams{}.validate().empty());
}
