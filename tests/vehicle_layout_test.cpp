// The half and full car (docs/vehicle.md): the simulator against the exact
// linear answer (linear_car_response.hpp), the symmetric full car against
// the half car, the lanes against the run alone, and bad vehicle input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "core/control/car_lqr.hpp"
#include "core/model/car_model.hpp"
#include "core/model/linear_car_response.hpp"
#include "core/model/linear_passive_response.hpp"
#include "core/random/rng.hpp"
#include "core/road/iso8608.hpp"
#include "core/road/road_config.hpp"
#include "core/scenario/loop_parts.hpp"
#include "core/scenario/metric_columns.hpp"
#include "core/scenario/run_scenario.hpp"
#include "core/scenario/yaml_config.hpp"
#include "core/signal/wk_weighting.hpp"
#include "optimize/tuning/tuning_problem.hpp"
#include "tests/support/scratch_dir.hpp"

using namespace raisc;
namespace fs = std::filesystem;

namespace {

/// A linear (k_n = 0) passive car of layout l on class B at 40 km/h, 300 s.
ScenarioConfig linear_car(VehicleLayout l) {
  ScenarioConfig cfg;
  cfg.vehicle.layout = l;
  cfg.vehicle.car.front.spring_cubic = cfg.vehicle.car.rear.spring_cubic = 0.0;
  cfg.road.road_class = "B";
  cfg.simulation.duration = 300.0;
  cfg.simulation.dt = 5e-4;
  cfg.simulation.control_period = 5e-4;
  cfg.simulation.settle_time = 5.0;
  cfg.simulation.seed = 11;
  return cfg;
}

std::vector<Harmonic> track(const ScenarioConfig& cfg, std::uint64_t seed) {
  HarmonicRoadSpec spec = harmonic_spec(cfg.road, cfg.road.road_class[0]);
  Rng rng(seed);
  return iso8608_harmonics(spec, rng);
}

/// The exact answer for cfg's car on its road (the right track independent
/// when road.track_coherence says so).
CarRms exact(const ScenarioConfig& cfg, std::uint64_t road_seed) {
  const VehicleLayout l = cfg.vehicle.layout;
  std::vector<std::vector<Harmonic>> tracks{track(cfg, road_seed)};
  const bool two = l == VehicleLayout::full && cfg.road.track_coherence == "independent";
  if (two) tracks.push_back(track(cfg, derive_seed(road_seed, "right track")));
  std::vector<int> track_of;
  std::vector<double> lead;
  for (int i = 0; i < corner_count(l); ++i) {
    track_of.push_back(two && i % 2 == 1 ? 1 : 0);
    lead.push_back(cfg.vehicle.car.lead_time(l, i, cfg.road.speed()));
  }
  return linear_car_rms(cfg.vehicle, tracks, track_of, lead);
}

void check_linear(const ScenarioConfig& cfg) {
  const ScenarioRun run = run_scenario(cfg);
  REQUIRE(run.result.status == SimStatus::ok);
  const CarRms e = exact(cfg, run.road_seed);
  const Metrics& m = run.result.metrics;
  INFO(to_string(cfg.vehicle.layout) << ": heave " << m.rms_heave_acc << " exact " << e.heave_acc << ", pitch "
                                     << m.rms_pitch_acc << " exact " << e.pitch_acc << ", roll " << m.rms_roll_acc
                                     << " exact " << e.roll_acc);
  // Within 1 % (the goal is 3 %; the measured gaps are in docs/vehicle.md).
  CHECK(m.rms_heave_acc == Approx(e.heave_acc).epsilon(0.01));
  CHECK(m.rms_pitch_acc == Approx(e.pitch_acc).epsilon(0.01));
  CHECK(m.rms_body_acc_wk == Approx(e.heave_acc_wk).epsilon(0.01));  // the ISO 2631-1 weightings too
  CHECK(m.rms_pitch_acc_we == Approx(e.pitch_acc_we).epsilon(0.01));
  CHECK(m.vibration_total_value ==
        Approx(vibration_total_value(e.heave_acc_wk, e.pitch_acc_we, e.roll_acc_we)).epsilon(0.01));
  if (cfg.vehicle.layout == VehicleLayout::full) {
    CHECK(e.roll_acc > 0.1 * e.pitch_acc);  // independent tracks roll the body
    CHECK(m.rms_roll_acc == Approx(e.roll_acc).epsilon(0.01));
    CHECK(m.rms_roll_acc_we == Approx(e.roll_acc_we).epsilon(0.01));
  }
  for (int i = 0; i < cfg.vehicle.corners(); ++i) {
    const CornerMetrics& c = m.corner[static_cast<std::size_t>(i)];
    INFO("corner " << corner_name(cfg.vehicle.layout, i) << ": stroke " << c.rms_stroke << " exact "
                   << e.stroke[static_cast<std::size_t>(i)]);
    CHECK(c.rms_stroke == Approx(e.stroke[static_cast<std::size_t>(i)]).epsilon(0.01));
    CHECK(c.rms_tire_load_ratio == Approx(e.tire_load_ratio[static_cast<std::size_t>(i)]).epsilon(0.01));
    CHECK(c.rms_body_acc == Approx(e.body_acc[static_cast<std::size_t>(i)]).epsilon(0.01));
  }
}

struct Cli {
  int code;
  std::string out;
};
Cli raisc_cli(const std::string& args) {
  const fs::path dir = test::scratch("vehicle_layout_test");
  static int counter = 0;
  const std::string out = (dir / ("out_" + std::to_string(counter++) + ".txt")).string();
  const int st = std::system((std::string(RAISC_BINARY) + " " + args + " > " + out + " 2>&1").c_str());
  std::stringstream ss;
  ss << std::ifstream(out).rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

}  // namespace

TEST_CASE("vehicle: the linear passive half car (wheelbase delay) within 3 % of the exact answer", "[vehicle]") {
  check_linear(linear_car(VehicleLayout::half));
}

TEST_CASE("vehicle: the linear passive full car on independent tracks within 3 % of the exact answer", "[vehicle]") {
  ScenarioConfig cfg = linear_car(VehicleLayout::full);
  cfg.road.track_coherence = "independent";
  cfg.vehicle.car.full.anti_roll_front = 8000.0;  // and an anti-roll bar on one axle
  check_linear(cfg);
}

TEST_CASE("vehicle: the exact reference of a half car with no pitch coupling is two quarter cars", "[vehicle]") {
  // I_yy = M a b decouples the axles (dynamic index 1): each corner is then
  // the quarter car of its share, whose exact answer linear_passive_rms gives.
  ScenarioConfig cfg = linear_car(VehicleLayout::half);
  CarBody& b = cfg.vehicle.car.half;
  b.pitch_inertia = b.sprung_mass * b.front_distance * b.rear_distance;
  const CarRms e = exact(cfg, 7);
  VehicleParams q = cfg.vehicle.corner_car(0);
  q.spring_cubic = 0.0;
  const PassiveRms p = linear_passive_rms(q, track(cfg, 7));
  CHECK(e.stroke[0] == Approx(p.stroke).epsilon(1e-9));
  CHECK(e.stroke[1] == Approx(p.stroke).epsilon(1e-9));  // the same road, later
  CHECK(e.body_acc[0] == Approx(p.body_acc).epsilon(1e-9));
  CHECK(e.tire_load_ratio[1] == Approx(p.tire_load_ratio).epsilon(1e-9));
}

TEST_CASE("vehicle: a half car with I_yy = M a b is two quarter cars: its rear corner runs the quarter car's run", "[vehicle]") {
  // With the dynamic index 1 a force at one axle moves only that axle
  // (1/M + x_i x_j / I_yy = 0 for i != j): the rear corner, on the road at
  // t as the quarter car is, is the paper's quarter car (the default body
  // carries the paper's 342.5 kg per corner).
  for (const char* controller : {"passive", "skyhook", "lqr"}) {
    ScenarioConfig q;
    q.controller.type = controller;
    q.road.road_class = "B";
    q.simulation.duration = 10.0;
    ScenarioConfig h = q;
    h.vehicle.layout = VehicleLayout::half;
    CarBody& b = h.vehicle.car.half;
    b.pitch_inertia = b.sprung_mass * b.front_distance * b.rear_distance;
    const Metrics mq = run_scenario(q).result.metrics, mh = run_scenario(h).result.metrics;
    INFO(controller);
    CHECK(mh.corner[1].rms_stroke == Approx(mq.rms_stroke).epsilon(1e-9));
    CHECK(mh.corner[1].rms_body_acc == Approx(mq.rms_body_acc).epsilon(1e-9));
    CHECK(mh.corner[1].max_tire_load_ratio == Approx(mq.max_tire_load_ratio).epsilon(1e-9));
    CHECK(mh.corner[1].rms_force == Approx(mq.rms_force).margin(1e-9));
  }
}

TEST_CASE("vehicle: a symmetric full car on identical tracks has no roll and the half car's heave and pitch", "[vehicle]") {
  for (const char* controller : {"passive", "skyhook", "hosm", "lqr"}) {
    ScenarioConfig full;
    full.vehicle.layout = VehicleLayout::full;
    full.controller.type = controller;
    full.road.road_class = "C";
    full.simulation.duration = 6.0;
    ScenarioConfig half = full;
    half.vehicle.layout = VehicleLayout::half;
    const Metrics f = run_scenario(full).result.metrics, h = run_scenario(half).result.metrics;
    INFO(controller);
    CHECK(f.rms_roll_acc == 0.0);
    // The full car sums by axle (car_model.hpp), so each sum is exactly
    // twice the half car's: the same bits, the laws' own included.
    CHECK(f.rms_heave_acc == h.rms_heave_acc);
    CHECK(f.rms_body_acc_wk == h.rms_body_acc_wk);
    CHECK(f.rms_pitch_acc == h.rms_pitch_acc);
    CHECK(f.rms_pitch_acc_we == h.rms_pitch_acc_we);
    CHECK(f.vibration_total_value == h.vibration_total_value);
    CHECK(f.vibration_total_value > f.rms_body_acc_wk);
    CHECK(f.corner[0] == h.corner[0]);
    CHECK(f.corner[1] == h.corner[0]);
    CHECK(f.corner[2] == h.corner[1]);
    CHECK(f.corner[3] == h.corner[1]);
    CHECK(f.max_abs_stroke == std::max(f.corner[0].max_abs_stroke, f.corner[2].max_abs_stroke));
  }
}

TEST_CASE("vehicle: half and full cars in lanes give the run alone's bits", "[vehicle][lanes]") {
  for (const VehicleLayout l : {VehicleLayout::half, VehicleLayout::full})
    for (const char* controller : {"passive", "skyhook", "hosm", "lqr", "hybrid"}) {
      std::vector<ScenarioConfig> cfgs;
      for (int k = 0; k < 11; ++k) {
        ScenarioConfig c;
        c.vehicle.layout = l;
        c.controller.type = controller;
        c.road.road_class = std::string(1, static_cast<char>('A' + k % 3));
        c.road.track_coherence = k % 2 ? "independent" : "identical";
        c.simulation.duration = 2.0;
        c.simulation.settle_time = 0.5;
        c.simulation.seed = 3 + static_cast<std::uint64_t>(k % 4);
        if (k % 3 == 1) {  // a realistic suite: a Kalman filter per corner
          c.sensors.suite = "realistic";
          c.sensors.stroke.fitted = c.sensors.body_acc.fitted = c.sensors.wheel_acc.fitted = true;
          c.sensors.load_pressure.fitted = true;
        }
        if (std::string(controller) == "hosm") c.controller.hosm.kappa1 = 100.0 + 150.0 * (k % 5);
        cfgs.push_back(c);
      }
      std::vector<std::unique_ptr<PreparedRun>> runs;
      for (const auto& c : cfgs) runs.push_back(prepare_run(c));
      run_prepared(runs);
      for (std::size_t i = 0; i < cfgs.size(); ++i) {
        const ScenarioRun alone = run_scenario(cfgs[i]);
        INFO(to_string(l) << " " << controller << " run " << i << ": " << alone.result.message);
        CHECK(runs[i]->run.result.status == alone.result.status);
        CHECK(runs[i]->run.result.metrics == alone.result.metrics);  // every field, exactly
      }
    }
}

TEST_CASE("vehicle: the columns name each corner, the quarter layout keeps the quarter car's", "[vehicle]") {
  const std::string q = metric_columns_header(VehicleLayout::quarter);
  CHECK(q.find("front") == std::string::npos);
  const std::string f = metric_columns_header(VehicleLayout::full);
  for (const char* col : {"rms_heave_acc_m_s2", "rms_pitch_acc_rad_s2", "rms_roll_acc_rad_s2", "rms_stroke_front_left_m",
                          "max_tire_load_ratio_rear_right", "max_abs_force_rear_left_N"})
    CHECK_THAT(f, Catch::Contains(col));
  const std::string h = metric_columns_header(VehicleLayout::half);
  CHECK_THAT(h, Catch::Contains("rms_stroke_front_m") && Catch::Contains("max_tire_load_ratio_rear,"));
  CHECK(h.find("roll") == std::string::npos);
  CHECK(q == metric_columns_header());
}

TEST_CASE("vehicle: bad vehicle input exits 2 naming file, line and column, and writes nothing", "[vehicle][cli]") {
  const fs::path dir = test::scratch("vehicle_layout_test");
  const std::string metrics = (dir / "never.csv").string();
  auto bad = [&](const std::string& yaml, const std::string& expect) {
    const std::string file = (dir / "car.yaml").string();
    std::ofstream(file) << yaml;
    fs::remove(metrics);
    const Cli r = raisc_cli("simulate --config " + file + " --duration 2 --metrics " + metrics);
    INFO(yaml << "\n-> " << r.out);
    CHECK(r.code == 2);
    CHECK_THAT(r.out, Catch::Contains(expect));
    CHECK_FALSE(fs::exists(metrics));
  };
  bad("vehicle:\n  roll_inertia: 500\n", "car.yaml:2:3");  // a full-car key under layout quarter
  bad("vehicle:\n  roll_inertia: 500\n", "it belongs to layout: full");
  bad("vehicle:\n  layout: half\n  track_width: 1.5\n", "car.yaml:3:3");
  bad("vehicle:\n  layout: full\n  pitch_inertia: -3\n", "vehicle.pitch_inertia = -3: must be a finite number > 0");
  bad("vehicle:\n  layout: full\n  pitch_inertia: -3\n", "car.yaml:3:18");
  bad("vehicle:\n  layout: full\n  rear_distance: 0\n", "vehicle.rear_distance = 0");
  bad("vehicle:\n  layout: full\n  front:\n    dampng: 900\n", "did you mean 'vehicle.front.damping'");
  bad("vehicle:\n  layout: full\n  front:\n    dampng: 900\n", "car.yaml:4:5");
  bad("vehicle:\n  layout: sedan\n", "car.yaml:2:11");
  bad("vehicle:\n  layout: half\nroad:\n  track_coherence: independent\n", "it belongs to layout: full");
  // A good one runs, and writes the layout's columns.
  const std::string good = (dir / "good.yaml").string();
  std::ofstream(good) << "vehicle:\n  layout: full\n  front:\n    damping: 1200\nroad:\n  track_coherence: independent\n";
  const Cli r = raisc_cli("simulate --config " + good + " --duration 2 --metrics " + metrics);
  CHECK(r.code == 0);
  std::stringstream ss;
  ss << std::ifstream(metrics).rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains("rms_roll_acc_rad_s2") && Catch::Contains(",ok,"));
}

TEST_CASE("vehicle: the mode relay hands the corner behind the front's modes a lead later", "[vehicle]") {
  ModeRelay r({3, 0});
  // Lane 0: 3 samples late; -1 until the first mode has arrived.
  const int front[] = {1, 1, 2, 2, 2, 0, 0, 0, 0};
  std::vector<int> rear;
  for (long j = 0; j < 9; ++j) rear.push_back(r.pass(0, j, front[j]));
  CHECK(rear == std::vector<int>{-1, -1, -1, 1, 1, 2, 2, 2, 0});
  for (long j = 0; j < 4; ++j) CHECK(r.pass(1, j, static_cast<int>(j)) == j);  // lane 1: no lead
}

TEST_CASE("vehicle: the vehicle study checks, its quick profile runs, its tables are the full car's", "[vehicle][study]") {
  const std::string study = std::string(RAISC_SOURCE_DIR) + "/studies/vehicle.yaml";
  CHECK(raisc_cli("check " + study).code == 0);
  const std::string out = (test::scratch("vehicle_layout_test") / "vehicle_quick").string();
  fs::remove_all(out);
  const Cli r = raisc_cli("run " + study + " --profile quick --out " + out);
  INFO(r.out);
  REQUIRE(r.code == 0);
  std::string header;
  std::getline(std::ifstream(out + "/raisc.csv"), header);
  for (const char* col : {"rms_roll_acc_rad_s2", "vibration_total_value_m_s2", "max_tire_load_ratio_rear_right",
                          "rms_body_acc_decrease_pct"})
    CHECK_THAT(header, Catch::Contains(col));
  std::getline(std::ifstream(out + "/raisc_no_axle_preview_summary.csv"), header);
  CHECK_THAT(header, Catch::Contains("vibration_total_value_m_s2_mean"));
}

TEST_CASE("vehicle: a full car's trace names every corner and agrees with its metrics", "[vehicle]") {
  ScenarioConfig cfg;
  cfg.vehicle.layout = VehicleLayout::full;
  cfg.controller.type = "skyhook";
  cfg.road.road_class = "B";
  cfg.road.track_coherence = "independent";
  cfg.simulation.duration = 2.0;
  cfg.simulation.settle_time = 0.5;
  cfg.simulation.trace_decimation = 1;
  Trace tr;
  const ScenarioRun run = run_scenario(cfg, &tr);
  REQUIRE(run.result.status == SimStatus::ok);
  CHECK(tr.layout == VehicleLayout::full);
  CHECK(tr.rows.empty());
  REQUIRE(tr.car_rows.size() == static_cast<std::size_t>(cfg.simulation.steps() + 1));
  const std::string header = tr.csv_header();
  for (const char* col : {"t_s,true_class,heave_m", "roll_acc_rad_s2", "force_rear_right_N", "controller_mode_front_left"})
    CHECK_THAT(header, Catch::Contains(col));
  const auto& cols = car_trace_columns(VehicleLayout::full);
  auto column = [&](const std::string& name) {
    std::size_t i = 0;
    while (cols[i] != name) ++i;
    return i;
  };
  // The RMS over the trace's steps after the settle time are the metrics'.
  double heave2 = 0, stroke2 = 0;
  long n = 0;
  const std::size_t ha = column("heave_acc_m_s2"), sr = column("stroke_rear_right_m");
  for (const CarTraceRow& r : tr.car_rows)
    if (r.t >= cfg.simulation.settle_time - 1e-9) heave2 += r.values[ha] * r.values[ha], stroke2 += r.values[sr] * r.values[sr], ++n;
  CHECK(std::sqrt(heave2 / n) == Approx(run.result.metrics.rms_heave_acc).epsilon(1e-9));
  CHECK(std::sqrt(stroke2 / n) == Approx(run.result.metrics.corner[3].rms_stroke).epsilon(1e-9));
  CHECK(tr.comfort().size() == tr.car_rows.size());
  std::ostringstream os;
  tr.write_csv(os);
  std::string first;
  std::getline(std::istringstream(os.str()), first);
  CHECK(first == header);
}

TEST_CASE("vehicle: car_lqr's linear model is the plant's equations (k_n = 0) in its design state", "[vehicle][lqr]") {
  for (const VehicleLayout l : {VehicleLayout::half, VehicleLayout::full}) {
    VehicleParams v;
    v.layout = l;
    v.car.front.spring_cubic = v.car.rear.spring_cubic = 0.0;
    v.car.full.anti_roll_rear = 5000.0;
    const LinearCar lc = linear_car(v);
    const int nc = lc.corners, nb = lc.modes, n = lc.size();
    auto check = [&](const auto& model) {
      const auto& c = model.coeffs();
      using S = std::decay_t<decltype(c)>;
      constexpr int N = sizeof(S::x) / sizeof(double);
      CarStateT<double, N> s;
      s.z = 0.01, s.vz = -0.2, s.th = 0.003, s.vth = 0.05, s.vph = -0.04;
      if (N == 4) s.ph = -0.002;
      std::array<double, N> xr{}, u{};
      for (int i = 0; i < N; ++i) s.xw[i] = 0.002 * (i + 1), s.vw[i] = 0.1 * (i - 1.5), s.fa[i] = 100.0 * (i + 1);
      // A planar road under the wheels (the design's assumption): x_r = J r.
      const double r[3] = {0.004, -0.001, 0.0015};
      for (int i = 0; i < N; ++i) xr[i] = r[0] + c.x[i] * r[1] + (N == 4 ? c.y[i] * r[2] : 0.0);
      const CarStateT<double, N> ds = car_derivative<true>(c, s, xr, u);
      const CarAccT<double, N> acc = car_acc<true>(c, s, xr);
      Eigen::VectorXd x(n), f(nc), xdot(n);
      Eigen::VectorXd d(nc), e(nc);
      for (int i = 0; i < nc; ++i) d(i) = car_stroke(c, s, i), e(i) = s.xw[i] - xr[i], f(i) = s.fa[i];
      x.segment(0, nc) = d;
      x.segment(nc, nb) = lc.P * (d + e);
      x(nc + nb) = s.vz, x(nc + nb + 1) = s.vth;
      if (nb == 3) x(nc + nb + 2) = s.vph;
      for (int i = 0; i < nc; ++i) x(nc + 2 * nb + i) = s.vw[i];
      for (int i = 0; i < nc; ++i) xdot(i) = car_body_vel(c, s, i) - s.vw[i];
      xdot(nc) = s.vz, xdot(nc + 1) = s.vth;
      if (nb == 3) xdot(nc + 2) = s.vph;
      xdot(nc + nb) = acc.z, xdot(nc + nb + 1) = acc.th;
      if (nb == 3) xdot(nc + nb + 2) = acc.ph;
      for (int i = 0; i < nc; ++i) xdot(nc + 2 * nb + i) = ds.vw[i];
      const Eigen::VectorXd lin = lc.A * x + lc.B * f;  // the road at rest: no G term
      INFO(to_string(l) << "\n" << lin.transpose() << "\n" << xdot.transpose());
      CHECK((lin - xdot).norm() < 1e-9 * (1.0 + xdot.norm()));
    };
    if (l == VehicleLayout::half) check(CarModel<2>(v, ActuatorParams{}));
    else check(CarModel<4>(v, ActuatorParams{}));
  }
}

TEST_CASE("vehicle: car_lqr with ideal forces lowers the heave, and the force loop realises its exact answer", "[vehicle][lqr]") {
  for (const VehicleLayout l : {VehicleLayout::half, VehicleLayout::full}) {
    // The linear car on one road under both tracks (a plane under the
    // wheels: the design model is exact), class B, 40 km/h, 300 s.
    ScenarioConfig cfg = linear_car(l);
    cfg.controller.type = "car_lqr";
    cfg.simulation.dt = 1e-4;
    cfg.simulation.control_period = 2e-4;
    cfg.simulation.duration = 120.0;
    const ScenarioRun run = run_scenario(cfg);
    REQUIRE(run.result.status == SimStatus::ok);
    std::vector<double> lead;
    for (int i = 0; i < corner_count(l); ++i) lead.push_back(cfg.vehicle.car.lead_time(l, i, cfg.road.speed()));
    const Eigen::MatrixXd k = car_lqr_gain(cfg.vehicle, cfg.controller.lqr);
    const CarRms ideal = car_state_feedback_rms(cfg.vehicle, k, track(cfg, run.road_seed), lead);
    const CarRms passive = car_state_feedback_rms(cfg.vehicle, Eigen::MatrixXd::Zero(k.rows(), k.cols()),
                                                  track(cfg, run.road_seed), lead);
    const CarRms open_loop = exact(cfg, run.road_seed);  // the passive car's answer, another way
    CHECK(passive.heave_acc == Approx(open_loop.heave_acc).epsilon(1e-9));
    CHECK(passive.stroke[0] == Approx(open_loop.stroke[0]).epsilon(1e-9));
    const Metrics& m = run.result.metrics;
    INFO(to_string(l) << ": heave sim " << m.rms_heave_acc << " ideal force " << ideal.heave_acc << " passive "
                      << passive.heave_acc << "; pitch sim " << m.rms_pitch_acc << " ideal " << ideal.pitch_acc
                      << "; stroke0 sim " << m.corner[0].rms_stroke << " ideal " << ideal.stroke[0] << "; force0 sim "
                      << m.corner[0].rms_force << " ideal " << ideal.force[0]);
    CHECK(ideal.heave_acc < passive.heave_acc);
    // Through the hydraulic force loop the simulated car is held to the
    // ideal-force answer within 10 % (measured gaps in docs/vehicle.md).
    CHECK(m.rms_heave_acc == Approx(ideal.heave_acc).epsilon(0.10));
    CHECK(m.rms_pitch_acc == Approx(ideal.pitch_acc).epsilon(0.10));
    CHECK(m.corner[0].rms_stroke == Approx(ideal.stroke[0]).epsilon(0.10));
    CHECK(m.corner[0].rms_force == Approx(ideal.force[0]).epsilon(0.10));
  }
}

TEST_CASE("vehicle: the toolchain's quarter-car-only parts refuse a car, the rest take it", "[vehicle][cli]") {
  // Robust tuning's sprung-mass scatter moves a car's body (its mass and
  // inertias), the controller staying designed on the nominal car.
  ScenarioConfig cfg;
  cfg.vehicle.layout = VehicleLayout::full;
  const Realisation r = realisation_of(cfg, 7, 0.2);
  const double f = realisation_mass_factor(7, 0.2);
  REQUIRE(f != 1.0);
  CHECK(r.cfg.vehicle.car.full.sprung_mass == cfg.vehicle.car.full.sprung_mass * f);
  CHECK(r.cfg.vehicle.car.full.roll_inertia == cfg.vehicle.car.full.roll_inertia * f);
  REQUIRE(r.design);
  CHECK(r.design->vehicle.car.full.sprung_mass == cfg.vehicle.car.full.sprung_mass);
  // The closed forms of the quarter car are refused, not silently used.
  const fs::path dir = test::scratch("vehicle_layout_test");
  const Cli h2 = raisc_cli("pareto --model h2 --road B --set vehicle.layout=full --objectives "
                           "rms_body_acc,sigma3_tire_load_ratio --out " + (dir / "never_h2.csv").string());
  CHECK(h2.code == 2);
  CHECK_THAT(h2.out, Catch::Contains("quarter car's closed form"));
  CHECK_FALSE(fs::exists(dir / "never_h2.csv"));
  const Cli ps = raisc_cli("passive-study --set vehicle.layout=half --out " + (dir / "never_ps.csv").string());
  CHECK(ps.code == 2);
  CHECK_FALSE(fs::exists(dir / "never_ps.csv"));
  const Cli tr = raisc_cli("simulate --controller car_lqr --duration 2 --metrics " + (dir / "never_q.csv").string());
  CHECK(tr.code == 2);
  CHECK_THAT(tr.out, Catch::Contains("set vehicle.layout half or full"));
}

TEST_CASE("vehicle: a two-track profile gives the full car its left and right tracks", "[vehicle][road]") {
  const fs::path dir = test::scratch("vehicle_layout_test");
  auto write = [&](const std::string& name, bool two, double right_scale) {
    std::ofstream f(dir / name);
    f << (two ? "distance_m,left_m,right_m\n" : "distance_m,elevation_m\n");
    for (int i = 0; i <= 4000; ++i) {
      const double d = 0.05 * i, z = 0.01 * std::sin(0.7 * d) + 0.004 * std::sin(5.3 * d);
      f << d << ',' << z;
      if (two) f << ',' << right_scale * z;
      f << '\n';
    }
    return (dir / name).string();
  };
  ScenarioConfig cfg;
  cfg.vehicle.layout = VehicleLayout::full;
  cfg.road.type = "profile";
  cfg.simulation.duration = 5.0;
  cfg.simulation.settle_time = 0.5;
  // Right = left: the same run as one track under both wheels, bit for bit.
  cfg.road.profile = write("one.csv", false, 1.0);
  const Metrics one = run_scenario(cfg).result.metrics;
  cfg.road.profile = write("same.csv", true, 1.0);
  cfg.road.track_coherence = "independent";
  const Metrics same = run_scenario(cfg).result.metrics;
  CHECK(same == one);
  CHECK(one.rms_roll_acc == 0.0);
  // A right track of its own rolls the body.
  cfg.road.profile = write("two.csv", true, 0.3);
  CHECK(run_scenario(cfg).result.metrics.rms_roll_acc > 0.01);
  // Independent tracks from a one-track profile: refused, naming the file.
  cfg.road.profile = (dir / "one.csv").string();
  CHECK_THROWS_WITH(run_scenario(cfg), Catch::Contains("one.csv") && Catch::Contains("two-track profile"));
}
