// The tuning engine end to end on short scenarios: thread-count
// independence, failed runs as finite infeasible points, the database it
// writes is what simulate --gains reads.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/scenario/controller_database.hpp"
#include "optimize/tuning/tune_controller.hpp"

using namespace raisc;

namespace {
ScenarioConfig short_scenario(const std::string& type) {
  ScenarioConfig c;
  c.controller.type = type;
  c.road.road_class = "B";
  c.simulation.duration = 1.5;
  c.simulation.settle_time = 0.5;
  return c;
}
}  // namespace

TEST_CASE("tuning a short scenario is identical for 1 and 2 threads", "[tuning]") {
  for (const char* optimizer : {"pso", "nlopt:GN_ISRES"}) {
    TuneOptions o;
    o.optimizer = optimizer;
    o.pso.swarm = 6;
    o.pso.iterations = 4;
    o.realisations = 2;
    o.held_out = 1;
    o.seed = 3;
    o.threads = 1;
    const TunedSet a = tune_controller(short_scenario("hosm"), o);
    o.threads = 2;
    const TunedSet b = tune_controller(short_scenario("hosm"), o);
    INFO(optimizer);
    CHECK(a.gains == b.gains);
    CHECK(a.tuning.evaluation.objective == b.tuning.evaluation.objective);
    CHECK(a.held_out.evaluation.objective == b.held_out.evaluation.objective);
    CHECK(a.result.evaluations == 24);
    for (std::size_t i = 0; i < a.gains.size(); ++i) {
      CHECK(a.gains[i] >= HosmParams::gain_ranges()[i].lo);
      CHECK(a.gains[i] <= HosmParams::gain_ranges()[i].hi);
    }
    REQUIRE(a.tuning_seeds.size() == 2);
    CHECK(a.tuning_seeds[0] != a.held_out_seeds[0]);
  }
}

TEST_CASE("a diverged run is infeasible with a finite worst fitness", "[tuning]") {
  ScenarioConfig c = short_scenario("skyhook");
  c.simulation.dt = 0.01;  // RK4 unstable on the hydraulic mode
  c.simulation.control_period = 0.01;
  TuningScenario s{c, {1}, "rms_body_acc"};
  const TuningProblem p(s);
  const Evaluation e = p.evaluate({2500.0, 0.0});
  CHECK_FALSE(e.ok);
  CHECK_FALSE(e.feasible());
  CHECK(e.objective == kFailedObjective);
  CHECK(std::isfinite(e.violation()));
  CHECK_THAT(e.status, Catch::StartsWith("diverged at t = "));
  // A feasible real run beats it.
  TuningScenario good{short_scenario("skyhook"), {1}, "rms_body_acc"};
  CHECK(better(TuningProblem(good).evaluate({2500.0, 0.0}), e));
}

TEST_CASE("constraints are g(x) <= 0 against the limits", "[tuning]") {
  TuningScenario s{short_scenario("skyhook"), {1}, "rms_body_acc"};
  const TuningProblem p(s);
  const GainScore g = p.score({2500.0, 0.0});
  REQUIRE(g.runs.size() == 1);
  CHECK(g.evaluation.constraints[0] == Approx(g.runs[0].max_abs_stroke / 0.08 - 1.0));
  CHECK(g.evaluation.constraints[1] == Approx(g.runs[0].max_abs_force / 1500.0 - 1.0));
  CHECK(g.evaluation.constraints[2] == Approx(g.runs[0].max_tire_load_ratio - 1.0));
  CHECK(g.evaluation.objective == Approx(g.runs[0].rms_body_acc));
  CHECK_THROWS_WITH(TuningProblem(TuningScenario{short_scenario("passive"), {1}, "rms_body_acc"}),
                    Catch::Contains("has no tuned gains"));
}
