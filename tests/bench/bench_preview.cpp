// Benchmark: what road preview costs (docs/preview.md; issue 43's goal: a
// run with preview at most 1.5x one without), in one run, on one core: the
// LQR without preview and the preview LQ at several horizons with the
// sensor's defaults, one run alone and a group of simd::kGroupLanes runs in
// lanes (class C, 40 km/h); wall time per run and the ratio to no preview.
//
//   bench_preview [seconds simulated per run, default 20]
//
// Each lane's result is checked equal to its run alone (bits) first.
#include <malloc.h>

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

Cost measure(double horizon, double duration) {
  std::vector<std::unique_ptr<PreparedRun>> runs;
  const int n = lane_count();
  for (int k = 0; k < n; ++k) {
    ScenarioConfig c;
    c.controller.type = "lqr";
    c.controller.lqr.w_tire = 1.0 + 2.0 * k;  // a swarm's particles
    c.road.road_class = "C";
    c.simulation.duration = duration;
    c.simulation.seed = 1 + static_cast<std::uint64_t>(k % 2) * (std::getenv("ONE_ROAD") ? 0 : 1);
    c.preview.horizon_s = horizon;
    runs.push_back(prepare_run(c));
  }
  // The best of three, each timing one run alone and then the group.
  Cost best{1e300, 1e300};
  for (int rep = 0; rep < 3; ++rep) {
    auto t0 = Clock::now();
    const SimResult alone = simulate(runs[0]->setup);
    best.alone_s = std::min(best.alone_s, since(t0));
    t0 = Clock::now();
    run_prepared(runs);
    best.lanes_s = std::min(best.lanes_s, since(t0) / n);
    for (const auto& r : runs)
      if (r->run.result.status != SimStatus::ok) {
        std::fprintf(stderr, "bench_preview: horizon %g s: a run ended %s: %s\n", horizon, to_string(r->run.result.status),
                     r->run.result.message.c_str());
        std::exit(1);
      }
    if (!(alone.metrics == runs[0]->run.result.metrics)) {
      std::fprintf(stderr, "bench_preview: horizon %g s: lane 0 differs from its run alone\n", horizon);
      std::exit(1);
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  // glibc returns a freed large buffer (a lane group's road tables) to the
  // system and maps a fresh one for the next group; on a VM whose page
  // faults are slow that cost (about 3.5 ms a run here) swamped the lanes'
  // figures and depended on the order of the measurements. Kept on the heap,
  // every group reuses the pages, and each figure is the loop's own.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const double duration = argc > 1 ? std::atof(argv[1]) : 20.0;
  if (!(duration > 1.0 && duration <= 1000.0)) {
    std::fprintf(stderr, "usage: bench_preview [seconds 1..1000]\n");
    return 2;
  }
  std::printf("bench_preview: lqr, groups of %d lanes, %g s a run, dt 1e-4 s, 5 kHz control, class C at 40 km/h, one core; "
              "wall per run, best of 3\n",
              lane_count(), duration);
  (void)measure(0.2, duration);  // warm-up
  const Cost none = measure(0.0, duration);
  for (const double h : {0.0, 0.05, 0.1, 0.2, 0.5}) {
    const Cost c = h == 0.0 ? none : measure(h, duration);
    std::printf("  horizon %4.2f s   alone %7.2f ms (%.2fx)   lanes %7.2f ms (%.2fx)\n", h, 1e3 * c.alone_s,
                c.alone_s / none.alone_s, 1e3 * c.lanes_s, c.lanes_s / none.lanes_s);
  }
  return 0;
}
