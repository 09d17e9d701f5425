// Benchmark: what an estimator costs in the closed loop. Skyhook (default
// gains) and HOSM-NSTSM (the paper's Table 2 class-B gains) on a class B
// road, controller at 5 kHz, one core, without an estimator (suite ideal:
// true states) and through each estimator of the realistic suite (sensors +
// direct / kalman / levant), the cases
// interleaved and repeated; the best of the repeats as steps per second, and
// the median ratio to the ideal run of the same repeat, and the Kalman
// filter's against direct's (the same sensors without an estimator), all in this one run;
// then the sensor noise's normal draw,
// Box-Muller (Rng::normal) beside Boost.Random's ziggurat (the sensor bank's).
//   build/bench_estimators [simulated seconds, default 10] [repeats, default 21]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <boost/random/normal_distribution.hpp>

#include "core/random/rng.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/scenario/run_scenario.hpp"

using namespace raisc;

namespace {
double seconds(const ScenarioConfig& cfg, long& steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const ScenarioRun r = run_scenario(cfg);
  steps = r.result.steps;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 21;
  if (!(duration >= 1.5 && duration <= 1e4) || reps < 1 || reps > 1000) {
    std::fprintf(stderr, "bench_estimators: simulated seconds must lie in [1.5, 1e4] (the settle time is 1 s) and "
                         "repeats in [1, 1000]\n");
    return 2;
  }
  for (const char* type : {"skyhook", "hosm"}) {
    // The ideal run and each estimator's, interleaved rep by rep so that a
    // slow spell of the machine hits them alike: the best throughput of
    // `reps`, and the cost as the median over reps of the time against the
    // ideal run of the same rep (this VM's speed drifts by 50 % within a
    // minute; a ratio of neighbours in time is what stays put).
    struct Case {
      std::string label;
      ScenarioConfig cfg;
      double best = 1e300;
      long steps = 0;
      std::vector<double> ratio;
    };
    std::vector<Case> cases;
    ScenarioConfig cfg;
    cfg.controller.type = type;
    cfg.road.road_class = "B";
    cfg.simulation.duration = duration;
    // HOSM-NSTSM with the paper's class-B gains: the same loop with and
    // without sensors (RMS 0.502 and 0.501 m/s^2 over 40 s); on C the
    // filter's loop falls into the oscillation, a different run.
    if (std::string(type) == "hosm") {
      const ControllerDatabase db = read_controller_database(std::string(RAISC_SOURCE_DIR) + "/studies/gains/paper_table2.yaml");
      ConfigSources src;
      apply_gain_set(db, choose_gain_set(db, "B", cfg.road), cfg, src);
    }
    cases.push_back({"ideal (true states) ", cfg, 1e300, 0, {}});
    for (const char* est : {"direct", "kalman", "levant"}) {
      ScenarioConfig c = cfg;
      c.sensors.suite = "realistic";
      c.sensors.estimator = est;
      if (!c.validate().empty()) {
        std::printf("%-8s sensors + %-7s    : not available (%s)\n", type, est, c.validate().c_str());
        continue;
      }
      cases.push_back({std::string("sensors + ") + est + std::string(10 - std::strlen(est), ' '), c, 1e300, 0, {}});
    }
    // And the filter against `direct` on the same sensors (the same run
    // without an estimator: the readings as they are), repeat by repeat.
    std::vector<double> kalman_over_direct;
    for (int rep = 0; rep < reps; ++rep) {
      double ideal = 0.0, direct = 0.0;
      for (auto& k : cases) {
        const double t = seconds(k.cfg, k.steps);
        k.best = std::min(k.best, t);
        if (&k == &cases.front()) ideal = t;
        else k.ratio.push_back(t / ideal);
        if (k.cfg.sensors.estimator == "direct" && &k != &cases.front()) direct = t;
        if (k.cfg.sensors.estimator == "kalman" && &k != &cases.front() && direct > 0.0)
          kalman_over_direct.push_back(t / direct);
      }
    }
    for (auto& k : cases) {
      std::printf("%-8s %s: %.2f M steps/s", type, k.label.c_str(), k.steps / k.best / 1e6);
      if (!k.ratio.empty()) {
        std::sort(k.ratio.begin(), k.ratio.end());
        std::printf(", cost %+.1f %% of the ideal run's time (median of %zu; %+.1f to %+.1f)",
                    100.0 * (k.ratio[k.ratio.size() / 2] - 1.0), k.ratio.size(), 100.0 * (k.ratio.front() - 1.0),
                    100.0 * (k.ratio.back() - 1.0));
      }
      std::printf("\n");
    }
    if (!kalman_over_direct.empty()) {
      std::sort(kalman_over_direct.begin(), kalman_over_direct.end());
      std::printf("%-8s the Kalman filter against direct (same sensors): cost %+.1f %% (median of %zu; %+.1f to %+.1f)\n",
                  type, 100.0 * (kalman_over_direct[kalman_over_direct.size() / 2] - 1.0), kalman_over_direct.size(),
                  100.0 * (kalman_over_direct.front() - 1.0), 100.0 * (kalman_over_direct.back() - 1.0));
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
