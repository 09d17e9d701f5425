#include "core/control/hybrid_hook.hpp"

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

const std::vector<GainRange>& HybridHookParams::gain_ranges() {
  static const std::vector<GainRange> r = {{"gain", 0.0, 20000.0, "hybrid damping G range"},
                                           {"alpha", 0.0, 1.0, "skyhook share alpha range"}};
  return r;
}

void HybridHookParams::describe(FieldRegistry& r, const std::string& p) {
  const auto& g = gain_ranges();
  auto range = [](const GainRange& x) { return "tuned, [" + rules::fmt(x.lo) + ", " + rules::fmt(x.hi) + "]"; };
  r.number(p + "gain", gain, "N s/m", "G of F_d = -G [alpha xb' - (1 - alpha) xw'] (" + range(g[0]) + ")");
  r.number(p + "alpha", alpha, "-", "skyhook share alpha: 1 skyhook, 0 groundhook (" + range(g[1]) + ")");
  ForceLoopParams::describe(r, p);
}

std::string HybridHookParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  return ForceLoopParams::validate();
}

std::unique_ptr<Controller> make_hybrid_hook_controller(const HybridHookParams& p, const ActuatorParams& model) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  const HybridHookLaw::Coeffs<double> c{p.gain * p.alpha, p.gain * (1.0 - p.alpha),
                                        ForceLoop(model, p.force_bandwidth, p.force_limit).coeffs()};
  return std::make_unique<LawController<HybridHookLaw>>("hybrid", c);
}

}  // namespace raisc
