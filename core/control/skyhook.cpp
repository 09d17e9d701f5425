#include "core/control/skyhook.hpp"

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

const std::vector<GainRange>& SkyhookParams::gain_ranges() {
  static const std::vector<GainRange> r = {{"c_sky", 0.0, 20000.0, "skyhook damping range"},
                                           {"c_ground", 0.0, 5000.0, "groundhook damping range"}};
  return r;
}

void SkyhookParams::describe(FieldRegistry& r, const std::string& p) {
  r.number(p + "c_sky", c_sky, "N s/m", "skyhook damping, F_d = -c_sky xb' (tuned, [0, 20000])");
  r.number(p + "c_ground", c_ground, "N s/m", "groundhook damping, - c_ground xw' (tuned, [0, 5000])");
  ForceLoopParams::describe(r, p);
}

std::string SkyhookParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  return ForceLoopParams::validate();
}

std::unique_ptr<Controller> make_skyhook_controller(const SkyhookParams& p, const ActuatorParams& model) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  const StateFeedbackCoeffs<double> law{0.0, p.c_sky, 0.0, p.c_ground,
                                        ForceLoop(model, p.force_bandwidth, p.force_limit).coeffs()};
  return std::make_unique<LawController<StateFeedbackLaw>>("skyhook", law);
}

}  // namespace raisc
