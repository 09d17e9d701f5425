// Actuator identification with Ceres: recovery from noise-free and noisy
// synthetic bench data started a factor of 3 off, robust loss, bad data
// and unidentifiable records.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/config/config_error.hpp"
#include "optimize/fitting/actuator_fit.hpp"

using namespace raisc;

namespace {
ActuatorFitOptions off_by_three() {
  ActuatorFitOptions o;
  o.initial.alpha *= 3.0;
  o.initial.leakage /= 3.0;
  o.initial.valve_width *= 3.0;
  return o;
}
double truth_of(const std::string& name, const ActuatorParams& a) {
  return name == "alpha" ? a.alpha : name == "C_tp" ? a.leakage : a.discharge_coefficient * a.valve_width;
}
std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "raisc_fit_test";
  std::filesystem::create_directories(dir);
  const std::string p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("noise-free bench data: parameters recovered to 1e-6 from a factor of 3 off", "[fit]") {
  const ActuatorParams truth;
  const BenchRecord r = make_synthetic_bench(truth, SyntheticBenchOptions{});
  const ActuatorFitResult f = fit_actuator(r, off_by_three());
  REQUIRE(f.status == FitStatus::ok);
  for (const auto& p : f.parameters) {
    INFO(p.name << " fitted " << p.value << " true " << truth_of(p.name, truth));
    CHECK(std::abs(p.value / truth_of(p.name, truth) - 1.0) < 1e-6);
  }
  CHECK(f.residual_rms < 1e-6);
}

TEST_CASE("1 % force noise: within 2 % and within 3 standard errors", "[fit]") {
  const ActuatorParams truth;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    SyntheticBenchOptions b;
    b.noise = 0.01;
    b.seed = seed;
    const BenchRecord r = make_synthetic_bench(truth, b);
    const ActuatorFitResult f = fit_actuator(r, off_by_three());
    REQUIRE(f.status == FitStatus::ok);
    for (const auto& p : f.parameters) {
      const double t = truth_of(p.name, truth);
      INFO("seed " << seed << " " << p.name << " fitted " << p.value << " +- " << p.std_error << " true " << t);
      CHECK(std::abs(p.value / t - 1.0) < 0.02);
      REQUIRE(p.std_error > 0.0);
      CHECK(std::abs(p.value - t) < 3.0 * p.std_error);
    }
  }
}

TEST_CASE("a Huber loss resists outliers that bias least squares", "[fit]") {
  const ActuatorParams truth;
  SyntheticBenchOptions b;
  b.noise = 0.002;
  BenchRecord r = make_synthetic_bench(truth, b);
  for (std::size_t i = 100; i < r.f.size(); i += 97) r.f[i] += (i % 2 ? 1 : -1) * 400.0 + 300.0;  // gross outliers
  ActuatorFitOptions ls = off_by_three();
  const ActuatorFitResult plain = fit_actuator(r, ls);
  ActuatorFitOptions hub = off_by_three();
  hub.huber_scale = 5.0;
  const ActuatorFitResult robust = fit_actuator(r, hub);
  REQUIRE(robust.status == FitStatus::ok);
  double err_plain = 0, err_robust = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = truth_of(robust.parameters[i].name, truth);
    err_plain = std::max(err_plain, std::abs(plain.parameters[i].value / t - 1.0));
    err_robust = std::max(err_robust, std::abs(robust.parameters[i].value / t - 1.0));
  }
  INFO("max relative error: least squares " << err_plain << ", Huber " << err_robust);
  CHECK(err_robust < 0.5 * err_plain);
  CHECK(err_robust < 0.01);
}

TEST_CASE("records that cannot identify the parameters say so", "[fit]") {
  const ActuatorParams truth;
  SyntheticBenchOptions b;
  b.command_amplitude = 0.0;
  const ActuatorFitResult c = fit_actuator(make_synthetic_bench(truth, b), ActuatorFitOptions{});
  CHECK(c.status == FitStatus::not_identifiable);
  CHECK_THAT(c.message, Catch::Contains("valve command is constant"));
  b = SyntheticBenchOptions{};
  b.velocity_amplitude = 0.0;  // without piston motion alpha only appears in products
  const ActuatorFitResult v = fit_actuator(make_synthetic_bench(truth, b), ActuatorFitOptions{});
  CHECK(v.status == FitStatus::not_identifiable);
  CHECK_THAT(v.message, Catch::Contains("alpha"));
  // The same record is fine once alpha is fixed.
  ActuatorFitOptions fixed;
  fixed.fit = {"C_tp", "Cd_w"};
  CHECK(fit_actuator(make_synthetic_bench(truth, b), fixed).status == FitStatus::ok);
}

TEST_CASE("bad bench files are rejected with the file, line and rule", "[fit][csv]") {
  const double ap = 3.35e-4;
  CHECK_THROWS_WITH(read_bench_csv(write("nohead.csv", "0,0,0,0\n1,0,0,0\n"), ap), Catch::Contains("needs a header"));
  CHECK_THROWS_WITH(read_bench_csv(write("cols.csv", "time_s,valve_command_m,force_N\n0,0,0\n"), ap),
                    Catch::Contains("missing column 'piston_velocity_m_s'") && Catch::Contains("time_s, valve_command_m, force_N"));
  CHECK_THROWS_WITH(read_bench_csv(write("out.csv", "time_s,valve_command_m,piston_velocity_m_s\n0,0,0\n"), ap),
                    Catch::Contains("force_N or load_pressure_Pa"));
  CHECK_THROWS_WITH(read_bench_csv(write("nan.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,nan\n"), ap),
                    Catch::Contains("nan.csv:2:4") && Catch::Contains("finite number"));
  std::string rows = "time_s,valve_command_m,piston_velocity_m_s,force_N\n";
  for (int i = 0; i < 60; ++i) rows += std::to_string(i == 30 ? 29 : i) + ",1e-7,0,1\n";
  CHECK_THROWS_WITH(read_bench_csv(write("time.csv", rows), ap), Catch::Contains("time.csv:32") && Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(read_bench_csv(write("short.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,0\n1,0,0,0\n"), ap),
                    Catch::Contains("needs at least 50"));
  // A load pressure column is converted with A_p; extra columns are listed.
  std::string p = "time_s,valve_command_m,piston_velocity_m_s,load_pressure_Pa,temperature_C\n";
  for (int i = 0; i < 60; ++i) p += std::to_string(i * 1e-3) + ",0,0,1e6,20\n";
  const BenchRecord r = read_bench_csv(write("pressure.csv", p), ap);
  CHECK(r.force_source == "load_pressure_Pa");
  CHECK(r.f[0] == Approx(1e6 * ap));
  REQUIRE(r.ignored_columns.size() == 1);
  CHECK(r.ignored_columns[0] == "temperature_C");
  ActuatorFitOptions bad;
  bad.fit = {"beta_e"};
  CHECK_THROWS_WITH(fit_actuator(r, bad), Catch::Contains("--fit beta_e"));
}
