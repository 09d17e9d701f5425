// HOSM-NSTSM (eqs 10-22): the analytic sliding-surface derivative against a
// finite difference along the plant's flow, the closed-loop identity
// S' = u_r + Delta of eq (23), regulation, validation of the gains.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/control/hosm_nstsm.hpp"
#include "core/model/quarter_car.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
LawInput<double> measure(const QuarterCar& car, const PlantState& s, double xf) {
  return law_input(measure_plant(car, s, xf, 0.0));
}
PlantState axpy(const PlantState& s, double h, const PlantState& d) {
  return {s.xb + h * d.xb, s.vb + h * d.vb, s.xw + h * d.xw, s.vw + h * d.vw, s.fa + h * d.fa};
}

// States along a class-B trajectory under the controller itself.
std::vector<TraceRow> trajectory(HosmParams p) {
  ScenarioConfig cfg;
  cfg.controller.type = "hosm";
  cfg.controller.hosm = p;
  cfg.road.road_class = "B";
  cfg.simulation.duration = 3.0;
  cfg.simulation.trace_decimation = 997;
  Trace tr;
  run_scenario(cfg, &tr);
  return tr.rows;
}
}  // namespace

TEST_CASE("S' of eqs (12)-(14) matches a finite difference of S along the flow", "[hosm]") {
  const VehicleParams v;
  const ActuatorParams a;
  const QuarterCar car(v, a);
  for (bool paper_gammas : {true, false}) {
    HosmParams p;
    p.use_tire_deflection = true;  // sigma0'' exact, so S is a function of the state
    if (!paper_gammas) {
      p.gamma1 = 3.0;
      p.gamma3 = 0.33;
    }
    const HosmCoeffs<double> c = hosm_coeffs(p, v, a);
    const double M = (v.sprung_mass + v.unsprung_mass) / (v.sprung_mass * v.unsprung_mass);
    int checked = 0, law_checked = 0;
    for (const TraceRow& r : trajectory(p)) {
      const PlantState s{r.xb, r.vb, r.xw, r.vw, r.fa};
      const double xf = r.road, xfd = 0.05, i1 = 0.3, i2 = -0.2;
      const HosmTerms t = hosm_terms(c, measure(car, s, xf), i1, i2);
      if (std::abs(t.s0d) < 1e-3 || std::abs(t.s1d) < 1e-3) continue;
      const double u = 3e-6;
      const PlantState ds = car.derivative<true>(s, xf, u);
      const double h = 1e-7;
      const double sp = hosm_terms(c, measure(car, axpy(s, h, ds), xf + h * xfd), i1 + h * t.sig_s2, i2).S;
      const double sm = hosm_terms(c, measure(car, axpy(s, -h, ds), xf - h * xfd), i1 - h * t.sig_s2, i2).S;
      const double fd = (sp - sm) / (2 * h);
      const double fu_dot = v.tire_stiffness / v.unsprung_mass * (s.vw - xfd);
      const double s0ddd = M * car.lambda1(s.fa, u) * u + t.phi2 + t.phi1_dot + fu_dot;
      const double analytic = p.Theta * t.sig_s2 + p.beta1 * p.beta2 * t.s0d + t.f1 * t.s0dd +
                              t.f2 * t.s0dd * t.s0dd + t.f3 * s0ddd;
      INFO("gammas " << p.gamma1 << "," << p.gamma2 << "," << p.gamma3 << " t = " << r.t << " fd " << fd
                     << " analytic " << analytic);
      CHECK(analytic == Approx(fd).epsilon(1e-4).margin(1e-6 * std::abs(t.f3 * s0ddd)));
      ++checked;
      if (t.f3 < p.epsilon) continue;  // the guard of eq (22) is active
      // Eq (17) is the same derivative split into known parts: with U of
      // eq (19), S' = u_r + f3 f_u' (eq 23 with Delta = f3 f_u').
      const double lam = car.lambda1(s.fa, t.u);
      const double s0ddd_law = M * lam * t.u + t.phi2 + t.phi1_dot + fu_dot;
      const double sdot_law = p.Theta * t.sig_s2 + p.beta1 * p.beta2 * t.s0d + t.f1 * t.s0dd +
                              t.f2 * t.s0dd * t.s0dd + t.f3 * s0ddd_law;
      CHECK(sdot_law - t.f3 * fu_dot == Approx(t.u_r).epsilon(1e-6).margin(1e-8 * std::abs(t.f3 * fu_dot)));
      ++law_checked;
    }
    INFO("points checked: " << checked << ", with the guard inactive: " << law_checked);
    CHECK(checked >= 5);
    if (paper_gammas) CHECK(law_checked >= 3);
  }
}

TEST_CASE("disturbance-free regulation from an initial stroke", "[hosm]") {
  // Flat road, 2 cm initial stroke, the plant and the law in a hand-written
  // loop so that S (with its integral) is seen at every sample. With gammas
  // satisfying the paper's own rule gamma_i > 3 - i (the printed set
  // reversed, docs/controllers.md), |S| falls to a small bound in finite
  // time and stays there, the stroke error converges, and the command
  // stays within the valve limit.
  HosmParams p;
  p.gamma1 = 3.0;
  p.gamma3 = 0.33;
  p.use_tire_deflection = GENERATE(false, true);
  // With these exponents f3 ~ |s0'|^2 is small; the paper's epsilon = 0.8
  // would keep the guard of eq (22) active nearly always and slow the law
  // down by f3 / epsilon, so the regulation case uses a smaller guard.
  p.epsilon = 0.05;
  const VehicleParams v;
  const ActuatorParams a;
  const HosmCoeffs<double> c = hosm_coeffs(p, v, a);
  const QuarterCar car(v, a);
  PlantState s{0.02, 0, 0, 0, 0};
  HosmLaw::State<double> cs;
  const double h = 1e-4;
  const double s0 = std::abs(hosm_terms(c, measure(car, s, 0.0), 0.0, 0.0).S);
  const double bound = 0.02 * s0;
  double t_reach = 0.0, max_u = 0.0;  // t_reach: last time |S| was above the bound
  for (long n = 0; n < 100000; ++n) {  // 10 s
    const HosmTerms t = hosm_terms(c, measure(car, s, 0.0), cs.i1, cs.i2);
    if (std::abs(t.S) > bound) t_reach = n * h;
    const double u = std::clamp(HosmLaw::command(c, measure(car, s, 0.0), h, cs), -a.max_valve_opening, a.max_valve_opening);
    max_u = std::max(max_u, std::abs(hosm_terms(c, measure(car, s, 0.0), 0, 0).u));
    car.rk4_step<true>(s, 0.0, 0.0, 0.0, u, h);
    REQUIRE(s.finite());
  }
  INFO("tyre deflection measured: " << p.use_tire_deflection << ", |S(0)| " << s0
                                     << ", |S| < 2 % of it for good from t = " << t_reach
                                     << " s, final stroke " << s.stroke());
  CHECK(t_reach > 0.0);
  CHECK(t_reach < 2.0);
  CHECK(std::abs(s.stroke()) < 0.02 * 0.02);
  CHECK(max_u <= a.max_valve_opening);
}

TEST_CASE("gains outside Table 2's ranges and broken exponent rules are rejected", "[hosm]") {
  HosmParams p;
  p.kappa1 = 1200;
  CHECK_THAT(p.validate(), Catch::Contains("controller.kappa1 = 1200") && Catch::Contains("[0, 1000]"));
  p = HosmParams{};
  p.beta2 = -1;
  CHECK_THAT(p.validate(), Catch::Contains("controller.beta2 = -1") && Catch::Contains("[0, 50]"));
  p = HosmParams{};
  p.theta = 0.3;
  CHECK_THAT(p.validate(), Catch::Contains("1 - 2 beta + theta = 0"));
  p = HosmParams{};
  p.beta = 0.4;
  p.theta = -0.2;
  CHECK_THAT(p.validate(), Catch::Contains("0.5 <= beta < 1"));
  CHECK(HosmParams{}.validate().empty());
  p = HosmParams{};
  p.epsilon = 0;
  CHECK_THROWS_AS(hosm_coeffs(p, VehicleParams{}, ActuatorParams{}), ConfigError);
}

TEST_CASE("class-B figures of the paper's C_B do not depend on the integration step", "[hosm][convergence]") {
  // The controller runs at its 5 kHz sample rate; the plant step is halved
  // twice (1e-4, 5e-5, 2.5e-5 s).
  std::vector<Metrics> m;
  for (double dt : {1e-4, 5e-5, 2.5e-5}) {
    ScenarioConfig cfg;
    cfg.controller.type = "hosm";  // defaults: the paper's C_B and exponents
    cfg.road.road_class = "B";
    cfg.simulation.duration = 10.0;
    cfg.simulation.dt = dt;
    cfg.simulation.control_period = 2e-4;
    const auto r = run_scenario(cfg);
    REQUIRE(r.result.status == SimStatus::ok);
    m.push_back(r.result.metrics);
  }
  for (std::size_t i = 1; i < m.size(); ++i) {
    INFO("rms " << m[0].rms_body_acc << " " << m[i].rms_body_acc << " stroke " << m[0].max_abs_stroke << " "
                << m[i].max_abs_stroke << " force " << m[0].max_abs_force << " " << m[i].max_abs_force);
    CHECK(m[i].rms_body_acc == Approx(m[0].rms_body_acc).epsilon(0.002));
    CHECK(m[i].max_abs_stroke == Approx(m[0].max_abs_stroke).epsilon(0.01));
    CHECK(m[i].max_abs_force == Approx(m[0].max_abs_force).epsilon(0.02));
    CHECK(m[i].max_tire_load_ratio == Approx(m[0].max_tire_load_ratio).epsilon(0.01));
  }
}
