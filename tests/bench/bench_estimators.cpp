// Benchmark: what an estimator costs in the closed loop. Skyhook and
// HOSM-NSTSM on a class C road, controller at 5 kHz, one core, run three
// times each without an estimator (suite ideal: true states) and through
// each estimator of the realistic suite (sensors + direct / kalman /
// levant); the best of three, as steps per second and the ratio to the
// ideal run, all in this one run; then the sensor noise's normal draw,
// Box-Muller (Rng::normal) beside Boost.Random's ziggurat (the sensor bank's).
//   build/bench_estimators [simulated seconds, default 50]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <boost/random/normal_distribution.hpp>

#include "core/random/rng.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
double best_seconds(const ScenarioConfig& cfg, long& steps) {
  double best = 1e300;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    const ScenarioRun r = run_scenario(cfg);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    steps = r.result.steps;
  }
  return best;
}
}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 50.0;
  for (const char* type : {"skyhook", "hosm"}) {
    ScenarioConfig cfg;
    cfg.controller.type = type;
    cfg.road.road_class = "C";
    cfg.simulation.duration = duration;
    long steps = 0;
    const double ideal = best_seconds(cfg, steps);
    std::printf("%-8s ideal (true states)  : %.2f M steps/s\n", type, steps / ideal / 1e6);
    for (const char* est : {"direct", "kalman", "levant"}) {
      ScenarioConfig c = cfg;
      c.sensors.suite = "realistic";
      c.sensors.estimator = est;
      if (!c.validate().empty()) {
        std::printf("%-8s sensors + %-7s    : not available (%s)\n", type, est, c.validate().c_str());
        continue;
      }
      const double s = best_seconds(c, steps);
      std::printf("%-8s sensors + %-7s    : %.2f M steps/s, cost %+.1f %% of the ideal run's time\n", type, est,
                  steps / s / 1e6, 100.0 * (s / ideal - 1.0));
    }
  }
  const int n = 10000000;
  Rng a(1), b(1);
  double s1 = 0, s2 = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) s1 += a.normal();
  const auto t1 = std::chrono::steady_clock::now();
  boost::random::normal_distribution<double> zig;
  for (int i = 0; i < n; ++i) s2 += zig(b);
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("normal draw: Box-Muller %.1f ns, ziggurat %.1f ns (means %.4f %.4f)\n",
              std::chrono::duration<double>(t1 - t0).count() / n * 1e9,
              std::chrono::duration<double>(t2 - t1).count() / n * 1e9, s1 / n, s2 / n);
  return 0;
}
