// The plant: equilibrium, signs, the actuator model of eq (6)-(7), and the
// RK4 order of convergence on a smooth case.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/model/quarter_car.hpp"

using namespace raisc;

TEST_CASE("static equilibrium is a fixed point and signs follow eq (1)", "[plant]") {
  const QuarterCar car{VehicleParams{}, ActuatorParams{}};
  PlantState s;
  auto d = car.derivative<true>(s, 0.0, 0.0);
  CHECK(d.vb == 0.0);
  CHECK(d.vw == 0.0);
  CHECK(d.fa == 0.0);
  // Positive actuator force pushes the body up and the wheel down.
  s.fa = 100.0;
  d = car.derivative<true>(s, 0.0, 0.0);
  CHECK(d.vb == Approx(100.0 / 342.5));
  CHECK(d.vw == Approx(-100.0 / 40.0));
  // Road up -> wheel pushed up.
  d = car.derivative<false>(PlantState{}, 0.01, 0.0);
  CHECK(d.vw == Approx(268000.0 * 0.01 / 40.0));
  // Extension rate against a closed valve builds force against it:
  // -A_p^2 alpha (xb_dot - xw_dot).
  PlantState v;
  v.vb = 0.1;
  d = car.derivative<true>(v, 0.0, 0.0);
  CHECK(d.fa == Approx(-3.35e-4 * 3.35e-4 * 4.515e13 * 0.1));
}

TEST_CASE("valve flow follows the load-pressure square root of eq (35)", "[plant]") {
  const ActuatorParams a;
  const QuarterCar car{VehicleParams{}, a};
  const double k = a.piston_area * a.discharge_coefficient * a.valve_width * a.alpha / std::sqrt(a.fluid_density);
  CHECK(car.lambda1(0.0, 1e-5) == Approx(k * std::sqrt(a.supply_pressure)));
  // Opening in the direction of the load loses pressure drop.
  const double f = 1000.0;
  CHECK(car.lambda1(f, 1e-5) == Approx(k * std::sqrt(a.supply_pressure - f / a.piston_area)));
  CHECK(car.lambda1(f, -1e-5) == Approx(k * std::sqrt(a.supply_pressure + f / a.piston_area)));
  // Paper scale (docs/derivations.md "Plant"): a force rate of 1e5 N/s needs |U| ~ 1e-5 m.
  CHECK(car.lambda1(0.0, 1e-5) * 1e-5 == Approx(1.45e5).epsilon(0.05));
  // Leakage time constant alpha C_tp = 1 1/s.
  CHECK(a.alpha * a.leakage == Approx(1.0).epsilon(1e-3));
}

TEST_CASE("parameter validation names the field", "[plant]") {
  VehicleParams v;
  v.sprung_mass = -1.0;
  CHECK_THROWS_WITH(QuarterCar(v, ActuatorParams{}), Catch::Contains("vehicle.sprung_mass") && Catch::Contains("> 0"));
  ActuatorParams a;
  a.discharge_coefficient = 1.5;
  CHECK_THROWS_WITH(QuarterCar(VehicleParams{}, a), Catch::Contains("actuator.discharge_coefficient"));
  a = ActuatorParams{};
  a.fluid_density = std::nan("");
  CHECK_THROWS_WITH(QuarterCar(VehicleParams{}, a), Catch::Contains("actuator.fluid_density"));
}

namespace {
// Error at t = 0.5 s against a much finer reference for the smooth case:
// actuator present with a small constant valve command (the force stays far
// from P_s A_p, where the valve's square root is not smooth), cubic spring,
// smooth sinusoidal road.
double final_error(double h) {
  const QuarterCar car{VehicleParams{}, ActuatorParams{}};
  auto run = [&](double step) {
    PlantState s;
    const long n = std::lround(0.5 / step);
    auto road = [](double t) { return 0.001 * std::sin(2 * M_PI * 3.0 * t) + 0.0004 * std::sin(2 * M_PI * 11.0 * t); };
    for (long k = 0; k < n; ++k) {
      const double t = k * step;
      car.rk4_step<true>(s, road(t), road(t + 0.5 * step), road(t + step), 1e-7, step);
    }
    return s;
  };
  const PlantState ref = run(h / 64.0);
  const PlantState x = run(h);
  return std::abs(x.xb - ref.xb) / 1e-3 + std::abs(x.xw - ref.xw) / 1e-3 + std::abs(x.fa - ref.fa) / 1e3;
}
}  // namespace

TEST_CASE("RK4 converges at fourth order on a smooth case", "[plant][rk4]") {
  const double e1 = final_error(4e-4);
  const double e2 = final_error(2e-4);
  const double e3 = final_error(1e-4);
  INFO("errors " << e1 << " " << e2 << " " << e3 << " ratios " << e1 / e2 << " " << e2 / e3);
  CHECK(e1 / e2 == Approx(16.0).epsilon(0.2));
  CHECK(e2 / e3 == Approx(16.0).epsilon(0.2));
}
