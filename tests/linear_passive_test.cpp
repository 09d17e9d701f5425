// The simulator against the exact frequency-domain answer for the linear
// passive car (k_n = 0): long-run RMS of body acceleration, stroke and tyre
// load ratio under the same harmonic road, classes A, B, C, within 2 %.
#include <catch2/catch.hpp>

#include "core/scenario/scenario_config.hpp"
#include "core/model/linear_passive_response.hpp"
#include "core/road/iso8608.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

TEST_CASE("linear passive car matches the frequency-domain RMS within 2 %", "[linear]") {
  for (const char* cls : {"A", "B", "C"}) {
    ScenarioConfig cfg;
    cfg.vehicle.spring_cubic = 0.0;
    cfg.road.road_class = cls;
    cfg.simulation.duration = 300.0;
    cfg.simulation.dt = 5e-4;
    cfg.simulation.control_period = 5e-4;
    cfg.simulation.settle_time = 5.0;
    cfg.simulation.seed = 11;
    const ScenarioRun run = run_scenario(cfg);
    REQUIRE(run.result.status == SimStatus::ok);

    HarmonicRoadSpec spec;
    spec.gq0 = iso8608_gq0(cls[0]);
    spec.speed = cfg.road.speed();
    Rng rng(run.road_seed);
    const PassiveRms exact = linear_passive_rms(cfg.vehicle, iso8608_harmonics(spec, rng));
    INFO("class " << cls << ": sim " << run.result.metrics.rms_body_acc << " exact " << exact.body_acc);
    CHECK(run.result.metrics.rms_body_acc == Approx(exact.body_acc).epsilon(0.02));
    CHECK(run.result.metrics.rms_stroke == Approx(exact.stroke).epsilon(0.02));
    CHECK(run.result.metrics.rms_tire_load_ratio == Approx(exact.tire_load_ratio).epsilon(0.02));
    CHECK(run.result.metrics.rms_wheel_acc == Approx(exact.wheel_acc).epsilon(0.02));
  }
}

TEST_CASE("frequency response has the textbook limits", "[linear]") {
  const VehicleParams v;
  // Far below the body mode the car follows the road: stroke and tyre
  // deflection vanish.
  const auto lo = linear_passive_response(v, 0.01);
  CHECK(std::abs(lo.stroke) < 1e-3);
  CHECK(std::abs(lo.tire_deflection) < 1e-3);
  // Body mode near sqrt(k_s k_t / (k_s + k_t) / m_b) / 2 pi ~ 1.1 Hz: the
  // body amplifies the road there.
  const double fb = std::sqrt(v.spring_stiffness * v.tire_stiffness /
                              (v.spring_stiffness + v.tire_stiffness) / v.sprung_mass) /
                    (2 * M_PI);
  const auto at_body = linear_passive_response(v, fb);
  CHECK(std::abs(at_body.body_acc) / std::pow(2 * M_PI * fb, 2) > 1.5);
}
