// raisc design-bench: the D-optimal bench test stays within the bench's
// limits, carries more information than the default test, and the errors
// it predicts (Cramer-Rao) are the ones a fit of the generated record reaches.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/config/config_error.hpp"
#include "optimize/fitting/actuator_fit.hpp"
#include "optimize/fitting/bench_design.hpp"

using namespace raisc;

TEST_CASE("the designed bench test is within the limits and beats the default test", "[fit][design]") {
  const ActuatorParams nominal;
  BenchDesignOptions o;
  o.swarm = 12;
  o.iterations = 10;
  o.threads = 2;
  const BenchDesign d = design_bench(nominal, o);
  REQUIRE(d.feasible);
  const BenchLimits& l = o.limits;
  CHECK(d.peak_force <= l.max_force);
  CHECK(d.peak_load_pressure <= l.max_load_pressure);
  CHECK(d.bench.duration * d.bench.sample_rate <= l.max_samples);
  CHECK(d.bench.peak_velocity() <= l.max_piston_velocity);
  CHECK(d.bench.command_amplitude <= l.max_valve_opening);
  CHECK(d.bench.chirp_low <= d.bench.chirp_high);
  // The default bench test is feasible for these limits; the design has more information.
  const SyntheticBenchOptions def;
  const BenchInformation di = bench_information(nominal, def, l.force_noise);
  REQUIRE(di.ok);
  REQUIRE(di.peak_force <= l.max_force);
  INFO("log det: design " << d.log_det_information << ", default test " << di.log_det);
  CHECK(d.log_det_information > di.log_det);
  // Same seed, same design, any thread count.
  o.threads = 1;
  const BenchDesign d1 = design_bench(nominal, o);
  CHECK(d1.log_det_information == d.log_det_information);
  CHECK(d1.bench.sample_rate == d.bench.sample_rate);

  SECTION("a fit of the generated record reaches the expected standard errors") {
    SyntheticBenchOptions b = d.bench;  // force_noise = the load cell's, as designed
    REQUIRE(b.force_noise == l.force_noise);
    b.seed = 7;
    ActuatorFitOptions fo;
    fo.initial = scaled_start(nominal, 3.0);
    const ActuatorFitResult f = fit_actuator(make_synthetic_bench(nominal, b), fo);
    REQUIRE(f.status == FitStatus::ok);
    for (std::size_t j = 0; j < 3; ++j) {
      const auto& p = f.parameters[j];
      INFO(p.name << ": std error " << p.std_error << " expected " << d.expected_std_error[j] << "; error "
                  << p.value - d.nominal[j]);
      CHECK(p.std_error == Approx(d.expected_std_error[j]).epsilon(0.25));
      CHECK(std::abs(p.value - d.nominal[j]) < 3.0 * d.expected_std_error[j]);
    }
  }
}

TEST_CASE("limits that allow no identifying test are refused or reported", "[fit][design]") {
  {
    BenchDesignOptions tight;
    tight.limits.max_force = 1.0;  // every excitation that identifies the actuator loads it more
    tight.swarm = 6;
    tight.iterations = 2;
    const BenchDesign d = design_bench(ActuatorParams{}, tight);
    CHECK_FALSE(d.feasible);
    CHECK_THAT(d.status, Catch::Contains("> max_force 1 N") && Catch::Contains("relax that limit"));
  }
  BenchDesignOptions o;
  o.limits.max_frequency = 100;  // above min_sample_rate / 10
  CHECK_THROWS_WITH(design_bench(ActuatorParams{}, o), Catch::Contains("--max-frequency") && Catch::Contains("min_sample_rate / 10"));
  o = BenchDesignOptions{};
  o.limits.force_noise = 0;
  CHECK_THROWS_WITH(design_bench(ActuatorParams{}, o), Catch::Contains("--load-cell-noise"));
  o = BenchDesignOptions{};
  o.limits.max_samples = 1e9;
  CHECK_THROWS_WITH(design_bench(ActuatorParams{}, o), Catch::Contains("max_samples"));
}
