// Actuator identification with Ceres on records made by another integrator
// (the bench generator's adaptive Dormand-Prince reference, continuous
// inputs, exact root) with the valve command and the pressure drop crossing
// zero: recovery noise-free and with 1 % noise from a factor of 3 off, the
// same record at 500 Hz, 2 kHz and 10 kHz, weak directions, outliers,
// multiple shooting, bad data. The smoothed root and the input spline have
// their own known-answer tests.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/config/config_error.hpp"
#include "core/model/actuator_force_model.hpp"
#include "core/signal/cubic_spline.hpp"
#include "optimize/fitting/actuator_fit.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;

namespace {
ActuatorFitOptions off_by_three() {
  ActuatorFitOptions o;
  o.initial = scaled_start(ActuatorParams{}, 3.0);
  return o;
}
std::string write(const std::string& name, const std::string& text) {
  const auto dir = raisc::test::scratch("fit_test");
  const std::string p = (dir / name).string();
  std::ofstream(p) << text;
  return p;
}
/// Every `step`-th sample of r.
BenchRecord decimate(const BenchRecord& r, std::size_t step) {
  BenchRecord d;
  for (std::size_t i = 0; i < r.t.size(); i += step) {
    d.t.push_back(r.t[i]);
    d.u.push_back(r.u[i]);
    d.v.push_back(r.v[i]);
    d.f.push_back(r.f[i]);
  }
  return d;
}
}  // namespace

TEST_CASE("smoothed signed root: within delta^2/(4x^2) of the exact root, finite slope at 0", "[fit][model]") {
  const double delta = 1e4;
  for (double x : {1e4, 3e4, 1e5, 1e6, 1e7, -1e4, -1e5, -1e7}) {
    const double exact = smoothed_signed_sqrt(x, 0.0);
    CHECK(exact == Approx((x > 0 ? 1 : -1) * std::sqrt(std::abs(x))).epsilon(1e-15));
    const double rel = std::abs(smoothed_signed_sqrt(x, delta) / exact - 1.0);
    INFO("x = " << x << " relative deviation " << rel);
    CHECK(rel <= delta * delta / (4 * x * x) * 1.0001);
  }
  const double h = 1e-3;
  const double slope = (smoothed_signed_sqrt(h, delta) - smoothed_signed_sqrt(-h, delta)) / (2 * h);
  CHECK(slope == Approx(1.0 / std::sqrt(delta)).epsilon(1e-6));
}

TEST_CASE("input spline: fourth-order interpolation error on a sine", "[fit][model]") {
  auto max_error = [](double h) {
    std::vector<double> t, y;
    for (double x = 0; x <= 1.0 + 1e-12; x += h) t.push_back(x), y.push_back(std::sin(2 * std::numbers::pi * 3 * x));
    const CubicSpline s(t, y);
    double e = 0;
    // Inside the record (the natural end conditions cost accuracy at the ends).
    for (std::size_t i = t.size() / 4; i < 3 * t.size() / 4; ++i) {
      const double m = 0.5 * (t[i] + t[i + 1]);
      e = std::max(e, std::abs(s.at(i, m) - std::sin(2 * std::numbers::pi * 3 * m)));
    }
    return e;
  };
  const double e1 = max_error(1.0 / 50), e2 = max_error(1.0 / 100);
  INFO("errors " << e1 << " " << e2 << " ratio " << e1 / e2);
  CHECK(e1 / e2 > 14.0);  // 2^4 = 16 for O(h^4)
  CHECK(e1 / e2 < 18.0);
}

TEST_CASE("a record from another integrator with U and dp crossing zero: noise-free within 0.1 %", "[fit]") {
  const ActuatorParams truth;
  const BenchRecord r = make_synthetic_bench(truth, SyntheticBenchOptions{});
  const ActuatorFitResult f = fit_actuator(r, off_by_three());
  REQUIRE(f.status == FitStatus::ok);
  INFO("valve zero crossings " << f.valve_zero_crossings << ", dp sign changes " << f.pressure_sign_changes);
  CHECK(f.valve_zero_crossings >= 10);
  CHECK(f.pressure_sign_changes >= 1);
  for (const auto& p : f.parameters) {
    INFO(p.name << " fitted " << p.value << " true " << fitted_value(truth, p.name));
    CHECK(std::abs(p.value / fitted_value(truth, p.name) - 1.0) < 1e-3);
    CHECK(p.has_std_error);
    CHECK_FALSE(p.weak);
  }
}

TEST_CASE("1 % force noise: within 2 % and within 3 standard errors", "[fit]") {
  const ActuatorParams truth;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    SyntheticBenchOptions b;
    b.noise = 0.01;
    b.seed = seed;
    const ActuatorFitResult f = fit_actuator(make_synthetic_bench(truth, b), off_by_three());
    REQUIRE(f.status == FitStatus::ok);
    for (const auto& p : f.parameters) {
      const double t = fitted_value(truth, p.name);
      INFO("seed " << seed << " " << p.name << " fitted " << p.value << " +- " << p.std_error << " true " << t);
      CHECK(std::abs(p.value / t - 1.0) < 0.02);
      REQUIRE(p.std_error > 0.0);
      CHECK(std::abs(p.value - t) < 3.0 * p.std_error);
    }
  }
}

TEST_CASE("the same record at 500 Hz, 2 kHz and 10 kHz gives the same fit", "[fit]") {
  const ActuatorParams truth;
  SyntheticBenchOptions b;
  b.sample_rate = 10000;
  const BenchRecord clean = make_synthetic_bench(truth, b);
  b.noise = 0.01;
  const BenchRecord noisy = make_synthetic_bench(truth, b);
  const ActuatorFitResult c10 = fit_actuator(clean, off_by_three()), n10 = fit_actuator(noisy, off_by_three());
  REQUIRE(c10.status == FitStatus::ok);
  REQUIRE(n10.status == FitStatus::ok);
  for (std::size_t step : {5u, 20u}) {  // 2 kHz, 500 Hz
    const ActuatorFitResult c = fit_actuator(decimate(clean, step), off_by_three());
    const ActuatorFitResult n = fit_actuator(decimate(noisy, step), off_by_three());
    REQUIRE(c.status == FitStatus::ok);
    REQUIRE(n.status == FitStatus::ok);
    for (std::size_t j = 0; j < 3; ++j) {
      INFO(10000 / step << " Hz " << c.parameters[j].name << ": noise-free " << c.parameters[j].value << " vs "
                        << c10.parameters[j].value << "; 1 % noise " << n.parameters[j].value << " +- "
                        << n.parameters[j].std_error << " vs " << n10.parameters[j].value);
      // Noise-free the rate changes nothing the statistics could see ...
      CHECK(std::abs(c.parameters[j].value - c10.parameters[j].value) < 0.01 * n.parameters[j].std_error);
      // ... and the noisy sub-record lies within 3 standard deviations of the
      // difference of nested estimates, sqrt(se_coarse^2 - se_fine^2) (the
      // sub-record's samples are a subset of the full record's).
      const double sd = std::sqrt(std::pow(n.parameters[j].std_error, 2) - std::pow(n10.parameters[j].std_error, 2));
      CHECK(std::abs(n.parameters[j].value - n10.parameters[j].value) < 3.0 * sd);
    }
  }
}

TEST_CASE("multiple shooting gives the single-shooting fit with continuous segments", "[fit]") {
  const ActuatorParams truth;
  SyntheticBenchOptions b;
  b.noise = 0.01;
  const BenchRecord r = make_synthetic_bench(truth, b);
  const ActuatorFitResult one = fit_actuator(r, off_by_three());
  ActuatorFitOptions o = off_by_three();
  o.segments = 8;
  const ActuatorFitResult many = fit_actuator(r, o);
  REQUIRE(many.status == FitStatus::ok);
  REQUIRE(many.segment_forces.size() == 8);
  INFO("largest continuity gap " << many.max_continuity_gap << " N, residual RMS " << many.residual_rms << " N");
  CHECK(many.max_continuity_gap < 1e-2 * many.residual_rms);
  for (std::size_t j = 0; j < 3; ++j) {
    INFO(one.parameters[j].name << " " << one.parameters[j].value << " vs " << many.parameters[j].value);
    CHECK(std::abs(one.parameters[j].value - many.parameters[j].value) < 0.05 * one.parameters[j].std_error);
    CHECK(many.parameters[j].std_error == Approx(one.parameters[j].std_error).epsilon(0.05));
  }
}

TEST_CASE("an ill-conditioned record names its weak direction and still fits the rest", "[fit]") {
  const ActuatorParams truth;
  SECTION("valve closed: Cd_w is weak, alpha and C_tp fitted") {
    SyntheticBenchOptions b;
    b.command_amplitude = 0.0;
    const ActuatorFitResult f = fit_actuator(make_synthetic_bench(truth, b), off_by_three());
    REQUIRE(f.status == FitStatus::partly_identified);
    CHECK_THAT(f.message, Catch::Contains("weak: Cd_w"));
    REQUIRE(f.weak_directions.size() == 1);
    CHECK_THAT(f.weak_directions[0].text, Catch::Contains("log Cd_w"));
    for (const auto& p : f.parameters) {
      INFO(p.name << " " << p.value << " weak " << p.weak);
      CHECK(p.weak == (p.name == "Cd_w"));
      if (p.name != "Cd_w") {
        CHECK(std::abs(p.value / fitted_value(truth, p.name) - 1.0) < 1e-3);
        CHECK(p.has_std_error);
      }
    }
  }
  SECTION("a valve that barely moves, with noise: Cd_w's error is large, it is weak") {
    SyntheticBenchOptions b;
    b.command_amplitude = 1e-9;
    b.noise = 0.01;
    const ActuatorFitResult f = fit_actuator(make_synthetic_bench(truth, b), off_by_three());
    REQUIRE(f.status == FitStatus::partly_identified);
    for (const auto& p : f.parameters) {
      INFO(p.name << " " << p.value << " +- " << p.std_error << " weak " << p.weak);
      CHECK(p.weak == (p.name == "Cd_w"));
      if (p.name != "Cd_w") CHECK(std::abs(p.value - fitted_value(truth, p.name)) < 3.0 * p.std_error);
    }
  }
  SECTION("no piston motion: alpha only in products, nothing is identifiable") {
    SyntheticBenchOptions b;
    b.stroke = 0.0;
    const BenchRecord r = make_synthetic_bench(truth, b);
    const ActuatorFitResult f = fit_actuator(r, off_by_three());
    CHECK(f.status == FitStatus::not_identifiable);
    CHECK_THAT(f.message, Catch::Contains("alpha") && Catch::Contains("nothing is identifiable"));
    ActuatorFitOptions fixed = off_by_three();
    fixed.initial.alpha = truth.alpha;
    fixed.fit = {"C_tp", "Cd_w"};  // the same record is fine once alpha is known
    CHECK(fit_actuator(r, fixed).status == FitStatus::ok);
  }
}

TEST_CASE("glitches: a Huber loss resists them and reports them as outliers", "[fit]") {
  const ActuatorParams truth;
  SyntheticBenchOptions b;
  b.noise = 0.002;
  b.glitches = 40;
  b.glitch_size = 0.3;
  const BenchRecord r = make_synthetic_bench(truth, b);
  REQUIRE(r.glitch_samples.size() == 40);
  const ActuatorFitResult plain = fit_actuator(r, off_by_three());
  ActuatorFitOptions hub = off_by_three();
  hub.huber_scale = 30.0;  // about 2 noise standard deviations (0.2 % of a ~7 kN range): outliers beyond 10 c
  const ActuatorFitResult robust = fit_actuator(r, hub);
  REQUIRE(robust.status == FitStatus::ok);
  double err_plain = 0, err_robust = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double t = fitted_value(truth, robust.parameters[i].name);
    err_plain = std::max(err_plain, std::abs(plain.parameters[i].value / t - 1.0));
    err_robust = std::max(err_robust, std::abs(robust.parameters[i].value / t - 1.0));
  }
  INFO("max relative error: least squares " << err_plain << ", Huber " << err_robust);
  CHECK(err_robust < 0.5 * err_plain);
  CHECK(err_robust < 0.01);
  std::vector<std::size_t> found;
  for (const auto& o : robust.outliers) {
    found.push_back(o.sample);
    CHECK(o.weight < 0.1);
    CHECK(o.time == r.t[o.sample]);
  }
  CHECK(found == r.glitch_samples);  // every glitch, nothing else
  CHECK(plain.outliers.empty());     // no robust loss, no weights
}

TEST_CASE("bad bench files are rejected with the file, line and rule", "[fit][csv]") {
  const ActuatorParams a;
  const double ap = a.piston_area;
  CHECK_THROWS_WITH(read_bench_csv(write("nohead.csv", "0,0,0,0\n1,0,0,0\n"), a), Catch::Contains("needs a header"));
  CHECK_THROWS_WITH(read_bench_csv(write("cols.csv", "time_s,valve_command_m,force_N\n0,0,0\n"), a),
                    Catch::Contains("missing column 'piston_velocity_m_s'") && Catch::Contains("time_s, valve_command_m, force_N"));
  CHECK_THROWS_WITH(read_bench_csv(write("out.csv", "time_s,valve_command_m,piston_velocity_m_s\n0,0,0\n"), a),
                    Catch::Contains("force_N or load_pressure_Pa"));
  CHECK_THROWS_WITH(read_bench_csv(write("nan.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,nan\n"), a),
                    Catch::Contains("nan.csv:2:4") && Catch::Contains("finite number"));
  std::string rows = "time_s,valve_command_m,piston_velocity_m_s,force_N\n";
  for (int i = 0; i < 60; ++i) rows += std::to_string(i == 30 ? 29 : i) + ",1e-7,0,1\n";
  CHECK_THROWS_WITH(read_bench_csv(write("time.csv", rows), a), Catch::Contains("time.csv:32") && Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(read_bench_csv(write("short.csv", "time_s,valve_command_m,piston_velocity_m_s,force_N\n0,0,0,0\n1,0,0,0\n"), a),
                    Catch::Contains("needs at least 50"));
  // A force no actuator with this P_s and A_p produces (mN written as N):
  // refused at its first sample; one isolated spike is the robust loss's.
  std::string big = "time_s,valve_command_m,piston_velocity_m_s,force_N\n", spike = big;
  for (int i = 0; i < 60; ++i) {
    big += std::to_string(i * 1e-3) + ",1e-7,0," + (i >= 41 ? "2500000" : "2500") + "\n";
    spike += std::to_string(i * 1e-3) + ",1e-7,0," + (i == 41 ? "2500000" : "2500") + "\n";
  }
  CHECK_THROWS_WITH(read_bench_csv(write("big.csv", big), a),
                    Catch::Contains("big.csv:43:4") && Catch::Contains("and 18 more of 60") &&
                        Catch::Contains("beyond anything the actuator model produces") && Catch::Contains("unit"));
  CHECK(read_bench_csv(write("spike.csv", spike), a).f[41] == 2500000.0);
  // A load pressure column is converted with A_p; extra columns are listed.
  std::string p = "time_s,valve_command_m,piston_velocity_m_s,load_pressure_Pa,temperature_C\n";
  for (int i = 0; i < 60; ++i) p += std::to_string(i * 1e-3) + ",0,0,1e6,20\n";
  const BenchRecord r = read_bench_csv(write("pressure.csv", p), a);
  CHECK(r.force_source == "load_pressure_Pa");
  CHECK(r.f[0] == Approx(1e6 * ap));
  REQUIRE(r.ignored_columns.size() == 1);
  CHECK(r.ignored_columns[0] == "temperature_C");
  ActuatorFitOptions bad;
  bad.fit = {"beta_e"};
  CHECK_THROWS_WITH(fit_actuator(r, bad), Catch::Contains("--fit beta_e"));
}

TEST_CASE("a record the model cannot explain is a model_mismatch, not a silent bad fit", "[fit]") {
  const ActuatorParams truth;
  BenchRecord r = make_synthetic_bench(truth, SyntheticBenchOptions{});
  for (std::size_t i = 0; i < r.f.size(); ++i) r.f[i] = 1500.0 * std::sin(2 * std::numbers::pi * 37.0 * r.t[i]);  // unrelated to U, v
  const ActuatorFitResult f = fit_actuator(r, off_by_three());
  CHECK(f.status == FitStatus::model_mismatch);
  CHECK_THAT(f.message, Catch::Contains("explains"));
  CHECK_FALSE(usable(f.status));
}
