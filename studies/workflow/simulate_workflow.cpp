#include "studies/workflow/simulate_workflow.hpp"

#include <algorithm>
#include <cmath>

#include "core/signal/welch_psd.hpp"

namespace raisc {

SimulatedRun simulate_run(ScenarioConfig cfg, const std::optional<DesignModel>& design, const SimulateExtras& extras) {
  SimulatedRun out;
  const double rate = extras.sample_rate_hz > 0.0 ? extras.sample_rate_hz : extras.psd ? 400.0 : 0.0;
  if (rate > 0.0)
    cfg.simulation.trace_decimation = std::max(1, static_cast<int>(std::lround(1.0 / (rate * cfg.simulation.dt))));
  const bool traced = extras.trace || extras.psd;
  out.run = run_scenario(cfg, traced ? &out.trace : nullptr, design);
  if (extras.psd) {
    std::vector<double> acc;
    for (const auto& [t, a] : out.trace.comfort())
      if (t >= cfg.simulation.settle_time) acc.push_back(a);
    const double fs = 1.0 / (cfg.simulation.dt * cfg.simulation.trace_decimation);
    if (acc.size() >= 512) {
      const Psd psd = welch_psd(acc, fs, 512);
      for (std::size_t k = 1; k < psd.frequency.size() && psd.frequency[k] <= 50.0; ++k)
        out.psd.push_back({psd.frequency[k], psd.density[k]});
    }
  }
  return out;
}

}  // namespace raisc
