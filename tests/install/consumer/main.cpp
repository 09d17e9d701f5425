// One closed-loop run through the installed headers and library: the
// passive car on the default class-B road, its RMS body acceleration.
#include <cstdio>

#include "core/scenario/run_scenario.hpp"

int main() {
  raisc::ScenarioConfig cfg;
  cfg.simulation.duration = 2.0;
  cfg.simulation.settle_time = 0.5;
  const raisc::ScenarioRun r = raisc::run_scenario(cfg);
  std::printf("rms_body_acc_m_s2=%.6g status=%s\n", r.result.metrics.rms_body_acc, raisc::to_string(r.result.status));
  return r.result.status == raisc::SimStatus::ok && r.result.metrics.rms_body_acc > 0 ? 0 : 1;
}
