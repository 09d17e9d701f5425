// Benchmark: what a half and a full car cost against the quarter car, in one
// run, on one core: a group of simd::kGroupLanes runs of each layout in
// lanes (and one run alone), passive, skyhook, HOSM-NSTSM and HOSM-NSTSM
// through the realistic suite's Kalman filter per corner; wall time per run
// and the ratio to the quarter car's (issue 42's goal: a full car in lanes
// at most 5x a quarter car).
//
//   bench_vehicle [seconds simulated per run, default 10]
//
// The lane results are checked equal to the runs alone (bits) first.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/scenario/closed_loop.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Cost {
  double alone_s, lanes_s;  ///< per run
};

Cost measure(VehicleLayout l, const std::string& design, bool kalman, double duration) {
  std::vector<std::unique_ptr<PreparedRun>> runs;
  const int n = lane_count();
  for (int k = 0; k < n; ++k) {
    ScenarioConfig c;
    c.vehicle.layout = l;
    c.controller.type = design;
    c.road.road_class = "C";
    c.simulation.duration = duration;
    c.simulation.seed = 1 + static_cast<std::uint64_t>(k % 2);
    if (design == "hosm") c.controller.hosm.kappa1 = 100.0 + 50.0 * k;
    if (kalman) {
      c.sensors.suite = "realistic";
      c.sensors.stroke.fitted = c.sensors.body_acc.fitted = c.sensors.wheel_acc.fitted = c.sensors.load_pressure.fitted = true;
    }
    runs.push_back(prepare_run(c));
  }
  auto t0 = Clock::now();
  const SimResult alone = simulate(runs[0]->setup);
  const double alone_s = since(t0);
  t0 = Clock::now();
  run_prepared(runs);
  const double lanes_s = since(t0) / n;
  if (!(alone.metrics == runs[0]->run.result.metrics)) {
    std::fprintf(stderr, "bench_vehicle: %s %s: lane 0 differs from its run alone\n", to_string(l), design.c_str());
    std::exit(1);
  }
  return {alone_s, lanes_s};
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 10.0;
  if (!(duration > 1.0 && duration <= 1000.0)) {
    std::fprintf(stderr, "usage: bench_vehicle [seconds 1..1000]\n");
    return 2;
  }
  std::printf("bench_vehicle: groups of %d lanes, %g s a run, dt 1e-4 s, class C, one core; wall per run\n", lane_count(),
              duration);
  for (const auto& [design, kalman] : {std::pair{"passive", false}, std::pair{"skyhook", false}, std::pair{"hosm", false},
                                       std::pair{"hosm", true}}) {
    const Cost q = measure(VehicleLayout::quarter, design, kalman, duration);
    for (const VehicleLayout l : {VehicleLayout::quarter, VehicleLayout::half, VehicleLayout::full}) {
      const Cost c = l == VehicleLayout::quarter ? q : measure(l, design, kalman, duration);
      std::printf("  %-8s %-14s alone %7.2f ms (%.2fx)   lanes %7.2f ms (%.2fx the quarter car's)\n", to_string(l),
                  (std::string(design) + (kalman ? "+kalman" : "")).c_str(), 1e3 * c.alone_s, c.alone_s / q.alone_s,
                  1e3 * c.lanes_s, c.lanes_s / q.lanes_s);
    }
  }
  return 0;
}
