// Benchmark: closed-loop plant steps per second on one core.
//
//   bench_plant [seconds-simulated]
//
// 1. raw: the five-state plant (actuator present, fixed valve command),
//    RK4, road evaluated on the RK4 stage grid from its table, nothing else;
// 2. simulate(): the full loop with the constant-command controller sampled
//    every step, metrics, the Wk filter and divergence checks;
// 3. the road table build alone (make_road: harmonic synthesis).
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/control/fixed_command.hpp"
#include "core/model/quarter_car.hpp"
#include "core/road/road_config.hpp"
#include "core/scenario/closed_loop.hpp"

using namespace raisc;
using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 100.0;
  const double dt = 1e-4;
  RoadConfig rc;
  rc.road_class = "C";
  auto t0 = Clock::now();
  const RoadSignal road = make_road(rc, duration, 42);
  const double t_make = seconds_since(t0);
  const long n = std::lround(duration / dt);
  const RoadSampler xf(road, 0.5 * dt);

  const QuarterCar plant{VehicleParams{}, ActuatorParams{}};
  const double u = 1e-6;
  PlantState s;
  t0 = Clock::now();
  for (long k = 0; k < n; ++k) plant.rk4_step<true>(s, xf(2 * k), xf(2 * k + 1), xf(2 * k + 2), u, dt);
  const double t_raw = seconds_since(t0);
  std::printf("raw plant (5 states, RK4, road table): %ld steps in %.3f s = %.2f M steps/s (xb=%.3g)\n",
              n, t_raw, n / t_raw / 1e6, s.xb);

  const auto ctrl = make_constant_controller(u);
  SimulationSetup su;
  su.plant = &plant;
  su.road = &road;
  su.controller = ctrl.get();
  su.sim.duration = duration;
  su.sim.dt = dt;
  su.sim.control_period = dt;
  t0 = Clock::now();
  const SimResult r = simulate(su);
  const double t_sim = seconds_since(t0);
  std::printf("simulate() (constant command every step, metrics, Wk): "
              "%ld steps in %.3f s = %.2f M steps/s (rms_body_acc=%.4g)\n",
              r.steps, t_sim, r.steps / t_sim / 1e6, r.metrics.rms_body_acc);
  std::printf("road table (make_road, %.0f s at %.0f Hz): %.3f s\n", duration, rc.sample_rate, t_make);
  std::printf("raw plant with the road table build included: %.2f M steps/s\n", n / (t_raw + t_make) / 1e6);
  return 0;
}
