// Road preview (docs/preview.md): the preview LQ against its closed forms
// (cost and variances, time and frequency domain, the discrete weights
// against the continuous feedforward), the look-ahead sensor's placement
// of the road, horizon 0 as the design without preview bit for bit, the
// lanes, the gain in the closed loop and the shape of its degradation with
// noise, dropouts and a speed error, and the refusals of bad input.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/control/preview_lqr.hpp"
#include "core/road/iso8608.hpp"
#include "core/road/road_config.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/sensor/preview_sensor.hpp"
#include "tests/support/cli_run.hpp"

using namespace raisc;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

ScenarioConfig preview_case(double horizon, std::uint64_t seed = 3) {
  ScenarioConfig c;
  c.controller.type = "lqr";
  c.road.road_class = "C";
  c.simulation.duration = 20.0;
  c.simulation.seed = seed;
  c.preview.horizon_s = horizon;
  return c;
}

double rms_acc(const ScenarioConfig& c) {
  const ScenarioRun r = run_scenario(c);
  REQUIRE(r.result.status == SimStatus::ok);
  return r.result.metrics.rms_body_acc;
}

}  // namespace

TEST_CASE("preview LQ: the cost from its variances is the closed-form cost, and horizon 0 is the LQR's", "[preview]") {
  const VehicleParams v;
  for (const double wt : {0.0, 5.0, 100.0}) {
    LqrParams p;
    p.w_tire = wt;
    p.w_stroke = 1.0;
    const double phi = iso8608_velocity_intensity(iso8608_gq0('C'), 40.0 / 3.6);
    double last = 1e300;
    for (const double T : {0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8}) {
      const H2Response r = h2_preview_response(v, p, T, phi);
      const double j_var = lqr_cost(p, r), j_form = h2_preview_cost(v, p, T, phi);
      INFO("w_tire " << wt << ", horizon " << T << " s: " << j_var << " from the variances, " << j_form << " closed form");
      CHECK(rel(j_var, j_form) < 1e-6);
      CHECK(j_form < last);  // more preview, lower cost
      last = j_form;
    }
    const H2Response r0 = h2_preview_response(v, p, 0.0, phi), l0 = h2_response(v, lqr_gain(v, p), phi);
    CHECK(rel(r0.rms_body_acc, l0.rms_body_acc) < 1e-9);
    CHECK(rel(r0.rms_stroke, l0.rms_stroke) < 1e-9);
    CHECK(rel(r0.rms_tire_load_ratio, l0.rms_tire_load_ratio) < 1e-9);
    CHECK(rel(r0.rms_force, l0.rms_force) < 1e-9);
    // The gain converges: past 1.6 s (many body time constants) the horizon
    // buys under 2 % of all that preview can buy.
    const double j0 = h2_preview_cost(v, p, 0.0, phi), j16 = h2_preview_cost(v, p, 1.6, phi),
                 j32 = h2_preview_cost(v, p, 3.2, phi);
    INFO("w_tire " << wt << ": cost " << j0 << " without preview, " << j16 << " at 1.6 s, " << j32 << " at 3.2 s");
    CHECK(j16 - j32 < 0.02 * (j0 - j32));
  }
}

TEST_CASE("preview LQ: the frequency-domain response on a dense harmonic road is the white-road response", "[preview]") {
  const VehicleParams v;
  LqrParams p;
  const double phi = 1e-4;
  // Harmonics log-spaced over 0.005-2000 Hz with the amplitudes of a white
  // road velocity: one-sided height PSD 2 phi / w^2, so A = 2 sqrt(phi df) / w.
  std::vector<Harmonic> road;
  const int n = 40000;
  const double f0 = 0.005, f1 = 2000.0, q = std::pow(f1 / f0, 1.0 / n);
  for (int k = 0; k < n; ++k) {
    const double fa = f0 * std::pow(q, k), fb = fa * q, f = std::sqrt(fa * fb), w = 2 * std::numbers::pi * f;
    road.push_back({f, 2.0 * std::sqrt(phi * (fb - fa)) / w, 0.0});
  }
  for (const double T : {0.0, 0.1, 0.3}) {
    const H2Response a = harmonic_preview_response(v, p, T, road), b = h2_preview_response(v, p, T, phi);
    INFO("horizon " << T << " s: body acc " << a.rms_body_acc << " vs " << b.rms_body_acc << ", stroke " << a.rms_stroke
                    << " vs " << b.rms_stroke << ", S_c " << a.rms_tire_load_ratio << " vs " << b.rms_tire_load_ratio
                    << ", force " << a.rms_force << " vs " << b.rms_force);
    CHECK(rel(a.rms_body_acc, b.rms_body_acc) < 5e-3);
    CHECK(rel(a.rms_stroke, b.rms_stroke) < 5e-3);
    CHECK(rel(a.rms_tire_load_ratio, b.rms_tire_load_ratio) < 5e-3);
    CHECK(rel(a.rms_force, b.rms_force) < 5e-3);
  }
  // T = 0 is harmonic_response of the LQR's gain.
  const H2Response a0 = harmonic_preview_response(v, p, 0.0, road), h0 = harmonic_response(v, lqr_gain(v, p), road);
  CHECK(rel(a0.rms_body_acc, h0.rms_body_acc) < 1e-9);
  CHECK(rel(a0.rms_tire_load_ratio, h0.rms_tire_load_ratio) < 1e-9);
}

TEST_CASE("preview LQ: the discrete weights give the continuous feedforward of a road linear between the points",
          "[preview]") {
  const VehicleParams v;
  const LqrParams p;
  const LqrSolution s = lqr_solution(v, p);
  const LinearQuarterCar car = linear_quarter_car(v);
  const double T = 0.2;
  // The continuous feedforward R^-1 B' int_0^T exp(Ac' s) P G x'(s) ds of
  // x(s) = sin(w s) + 0.3 s, by composite Simpson on a fine grid.
  const double w = 2 * std::numbers::pi * 3.0;
  auto slope = [&](double t) { return w * std::cos(w * t) + 0.3; };
  const int m = 20000;
  const double h = T / m;
  const Eigen::Matrix4d step = (s.Ac.transpose() * h).exp();
  Eigen::Vector4d y = s.P * car.G;
  double ff = 0;
  for (int i = 0; i <= m; ++i) {
    ff += (car.B.dot(y) / s.R) * slope(i * h) * (i == 0 || i == m ? 1.0 : (i % 2 ? 4.0 : 2.0));
    y = step * y;
  }
  ff *= h / 3.0;
  double last_err = 1e300;
  for (const double dt : {4e-3, 2e-3, 1e-3, 5e-4}) {
    const int points = static_cast<int>(std::lround(T / dt)) + 1;
    const std::vector<double> c = preview_weights(s, car, dt, points);
    double sum = 0, mag = 0, dff = 0;
    for (int j = 0; j < points; ++j) {
      sum += c[static_cast<std::size_t>(j)];
      mag += std::abs(c[static_cast<std::size_t>(j)]);
      dff += c[static_cast<std::size_t>(j)] * (std::sin(w * j * dt) + 0.3 * j * dt);
    }
    CHECK(std::abs(sum) < 1e-12 * mag);  // a height offset does nothing
    const double err = std::abs(dff - ff);
    INFO("dt " << dt << ": discrete " << dff << ", continuous " << ff);
    CHECK(err < 1e-2 * std::abs(ff));
    CHECK(err < 0.3 * last_err);  // second order: a quarter per halving
    last_err = err;
  }
}

TEST_CASE("preview sensor: the points sit where the wheel will be, misplaced only by the speed error", "[preview]") {
  RoadConfig rc;
  rc.road_class = "C";
  const RoadSignal road = make_road(rc, 12.0, 5);
  const double v = rc.speed(), dt = 2e-4;
  PreviewParams p;
  p.horizon_s = 0.2;
  p.noise_m = 0.0;
  p.smoothing_m = 0.0;
  p.spacing_m = 1e-3;
  p.rate_hz = 5000.0;  // no hold: as many points as the design reads
  for (const double eps : {0.0, 0.05, -0.05}) {
    p.speed_error = eps;
    p.latency_s = 0.03;
    p.bias_m = 0.004;
    PreviewSensor s(p, road, v, dt, 9);
    REQUIRE(s.points() == 1001);
    std::vector<double> x(1001);
    s.fill(x.data());
    const double shift = eps * (0.2 + 0.03);
    double worst = 0;
    for (int i = 0; i <= 1000; i += 50) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(i)] - p.bias_m - road.at(i * dt + shift)));
    // The entering points, 4000 samples on.
    for (long k = 1; k <= 4000; ++k) {
      const double xn = s.next(k);
      if (k % 97 == 0) worst = std::max(worst, std::abs(xn - p.bias_m - road.at(k * dt + 0.2 + shift)));
    }
    INFO("speed error " << eps << ": worst distance " << worst << " m (linear between 1 mm samples)");
    CHECK(worst < 2e-6);
  }
}

TEST_CASE("preview: horizon 0 is the design without preview, bit for bit", "[preview]") {
  ScenarioConfig off = preview_case(0.0);
  ScenarioConfig zero = off;
  zero.preview.noise_m = 0.01;  // the sensor's other keys do not matter when it is off
  zero.preview.dropout = 0.3;
  zero.preview.latency_s = 0.1;
  ScenarioConfig plain;
  plain.controller.type = "lqr";
  plain.road.road_class = "C";
  plain.simulation.duration = 20.0;
  plain.simulation.seed = 3;
  const ScenarioRun a = run_scenario(plain), b = run_scenario(zero);
  CHECK(metrics_csv_row(plain, a) == metrics_csv_row(plain, b));
  CHECK(a.result.metrics == b.result.metrics);
  CHECK(zero.preview_points() == 0);
}

TEST_CASE("preview: in lanes every run gives its own run alone's bits", "[preview]") {
  std::vector<ScenarioConfig> cfgs;
  for (int k = 0; k < 11; ++k) {
    ScenarioConfig c = preview_case(0.05 + 0.05 * (k % 3), 20 + static_cast<std::uint64_t>(k % 4));
    c.simulation.duration = 3.0;
    c.simulation.settle_time = 0.5;
    c.preview.horizon_s = 0.15;  // one buffer length a group
    c.controller.lqr.w_tire = 1.0 + 10.0 * (k % 5);
    c.preview.dropout = 0.1 * (k % 2);
    c.preview.drift_m = 0.002 * (k % 3);
    c.preview.speed_error = 0.02 * (k % 3) - 0.02;
    cfgs.push_back(c);
  }
  std::vector<std::unique_ptr<PreparedRun>> runs;
  for (const auto& c : cfgs) runs.push_back(prepare_run(c));
  run_prepared(runs);
  for (std::size_t i = 0; i < cfgs.size(); ++i) {
    const ScenarioRun alone = run_scenario(cfgs[i]);
    INFO("run " << i);
    REQUIRE(alone.result.status == SimStatus::ok);
    CHECK(runs[i]->run.result.metrics == alone.result.metrics);
  }
}

TEST_CASE("preview: the closed loop's gain follows the closed form's, through the hydraulic actuator", "[preview]") {
  // Class C at 40 km/h, an exact sensor: the simulated RMS body
  // acceleration against the LQR without preview, and the closed form's
  // ratio on the simulator's harmonics (ideal force), horizon by horizon.
  ScenarioConfig c = preview_case(0.0);
  c.simulation.duration = 60.0;
  const double none = rms_acc(c);
  Rng phases(0);
  const auto road = iso8608_harmonics(harmonic_spec(c.road, 'C'), phases);
  const double closed_none = harmonic_preview_response(c.vehicle, c.controller.lqr, 0.0, road).rms_body_acc;
  double last = none;
  for (const double T : {0.05, 0.1, 0.2, 0.4}) {
    c.preview.horizon_s = T;
    c.preview.noise_m = 0.0;
    c.preview.smoothing_m = 0.0;
    const double sim = rms_acc(c) / none;
    const double form = harmonic_preview_response(c.vehicle, c.controller.lqr, T, road).rms_body_acc / closed_none;
    INFO("horizon " << T << " s: simulated ratio " << sim << ", closed form " << form);
    CHECK(sim < last / none);
    CHECK(std::abs(sim - form) < 0.05);
    last = sim * none;
  }
}

TEST_CASE("preview: the gain degrades smoothly with noise, dropouts and a speed error", "[preview]") {
  // The same draws scaled: RMS^2 = a + b sigma^2 holds for a linear loop;
  // the hydraulic one must stay within 3 % of the range of such a fit, and
  // every curve must rise monotonically.
  ScenarioConfig c = preview_case(0.2);
  c.simulation.duration = 30.0;
  std::vector<double> sig = {0.0, 0.001, 0.002, 0.003, 0.005, 0.008}, acc;
  for (const double s : sig) {
    c.preview.noise_m = s;
    acc.push_back(rms_acc(c));
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < sig.size(); ++i) {
    const double x = sig[i] * sig[i], y = acc[i] * acc[i];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double nn = static_cast<double>(sig.size());
  const double b = (nn * sxy - sx * sy) / (nn * sxx - sx * sx), a = (sy - b * sx) / nn;
  for (std::size_t i = 0; i < sig.size(); ++i) {
    INFO("noise " << sig[i] << " m: RMS " << acc[i] << ", fit " << std::sqrt(a + b * sig[i] * sig[i]));
    if (i) CHECK(acc[i] > acc[i - 1]);
    CHECK(std::abs(acc[i] * acc[i] - (a + b * sig[i] * sig[i])) < 0.03 * (acc.back() * acc.back() - acc.front() * acc.front()));
  }
  c.preview.noise_m = 0.003;
  double last = 0;
  for (const double d : {0.0, 0.2, 0.4, 0.6, 0.8}) {
    c.preview.dropout = d;
    const double r = rms_acc(c);
    INFO("dropout " << d << ": RMS " << r);
    CHECK(r >= last);
    last = r;
  }
  c.preview.dropout = 0.0;
  c.preview.latency_s = 0.05;
  last = 0;
  for (const double e : {0.0, 0.02, 0.05, 0.1, 0.2}) {
    c.preview.speed_error = e;
    const double up = rms_acc(c);
    c.preview.speed_error = -e;
    const double down = rms_acc(c);
    INFO("speed error +-" << e << ": RMS " << up << ", " << down);
    CHECK(std::min(up, down) >= last);
    last = std::min(up, down);
  }
  // However bad the preview, the design never does worse than no preview by
  // more than its noise's own cost, and no preview is below it: the last
  // (20 % speed error with 50 ms latency: 50 ms misplaced) loses most of the gain.
  CHECK(last < rms_acc(preview_case(0.0)) * 1.3);
}

TEST_CASE("preview: bad input is refused with exit 2 naming the key, nothing written", "[preview]") {
  using raisc::test::raisc_cli;
  const std::filesystem::path dir = raisc::test::scratch("preview_bad");
  const std::string out = (dir / "m.csv").string();
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"--controller lqr --set preview.horizon_s=-0.1", "preview.horizon_s = -0.1: must lie in [0, 5]"},
      {"--controller lqr --set preview.horizon_s=2", "beyond the sensor's range (preview.range_m = 15 m)"},
      {"--controller lqr --set preview.horizon_m=30", "preview.horizon_m = 30"},
      {"--controller skyhook --set preview.horizon_s=0.2", "controller skyhook cannot use road preview"},
      {"--controller hosm --set preview.horizon_s=0.2", "controller hosm cannot use road preview"},
      {"--controller lqr --set preview.horizon_s=0.2 --set preview.horizon_m=2", "not both"},
      {"--controller lqr --set preview.horizon_s=0.2 --set preview.dropout=1", "preview.dropout = 1"},
      {"--controller lqr --set preview.horizon_s=0.2 --set preview.rate_hz=10000", "preview.rate_hz = 10000"},
      {"--controller lqr --set preview.horizon_s=0.00001", "at least half a controller period"},
      {"--controller lqr --set preview.horizon_s=0.2 --set vehicle.layout=half", "quarter car only"},
  };
  for (const Case& k : cases) {
    const auto r = raisc_cli("simulate --duration 2 " + k.args + " --metrics " + out);
    INFO(k.args << " -> " << r.out);
    CHECK(r.code == 2);
    CHECK(r.out.find(k.says) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  const auto ok = raisc_cli("simulate --duration 2 --controller lqr --set preview.horizon_s=0.2 --metrics " + out);
  INFO(ok.out);
  CHECK(ok.code == 0);
  CHECK(std::filesystem::exists(out));
}

TEST_CASE("preview: the preview study checks, its quick profile runs, its report draws the preview figure", "[preview][study]") {
  using raisc::test::raisc_cli;
  const std::string study = std::string(RAISC_SOURCE_DIR) + "/studies/preview.yaml";
  REQUIRE(raisc_cli("check " + study).code == 0);
  const std::string out = (raisc::test::scratch("preview_study") / "quick").string();
  std::filesystem::remove_all(out);
  const auto r = raisc_cli("run " + study + " --profile quick --out " + out);
  INFO(r.out);
  REQUIRE(r.code == 0);
  // The bounds are named by their horizon; the design's decrease column is there.
  std::string line;
  std::ifstream summary(out + "/front_sc_h2p02_summary.csv");
  std::getline(summary, line);
  std::getline(summary, line);
  CHECK_THAT(line, Catch::StartsWith("lqr_h2_ideal_preview_0.2s,C,h2"));
  std::ifstream table(out + "/lqr_h02.csv");
  std::getline(table, line);
  CHECK_THAT(line, Catch::Contains("rms_body_acc_decrease_pct"));
  CHECK_THAT(raisc::test::slurp(out + "/report.html"), Catch::Contains("Road preview: decrease against the horizon"));
}
