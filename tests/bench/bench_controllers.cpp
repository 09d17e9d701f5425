// Benchmark: closed-loop steps per second for every controller, on one
// core, class C road, 100 s simulated (or argv[1] seconds), controller
// sampled every plant step (the worst case) and at the default 5 kHz.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/scenario/run_scenario.hpp"

using namespace raisc;

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 100.0;
  for (const char* type : {"passive", "hosm", "ihosm", "ann", "skyhook", "lqr"}) {
    for (double cp : {1e-4, 2e-4}) {
      ScenarioConfig cfg;
      cfg.controller.type = type;
      cfg.road.road_class = "C";
      cfg.simulation.duration = duration;
      cfg.simulation.dt = 1e-4;
      cfg.simulation.control_period = cp;
      const auto t0 = std::chrono::steady_clock::now();
      const ScenarioRun r = run_scenario(cfg);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%-8s control every %g s: %ld steps in %.3f s = %.2f M steps/s (road build included; status %s)\n",
                  type, cp, r.result.steps, s, r.result.steps / s / 1e6, to_string(r.result.status));
    }
  }
  return 0;
}
