#include "core/control/ann.hpp"

#include <algorithm>

#include "core/config/config_error.hpp"
#include "core/config/value_rules.hpp"

namespace raisc {

namespace {
std::vector<GainRange> make_ranges() {
  std::vector<GainRange> r;
  for (int i = 0; i < AnnParams::kHidden; ++i)
    for (int j = 0; j < AnnParams::kInputs; ++j)
      r.push_back({"w_h" + std::to_string(i) + "_" + std::to_string(j), -5.0, 5.0, "ANN weight range"});
  for (int i = 0; i < AnnParams::kHidden; ++i) r.push_back({"b_h" + std::to_string(i), -5.0, 5.0, "ANN weight range"});
  for (int i = 0; i < AnnParams::kHidden; ++i) r.push_back({"w_o" + std::to_string(i), -5.0, 5.0, "ANN weight range"});
  r.push_back({"b_o", -5.0, 5.0, "ANN weight range"});
  return r;
}
}  // namespace

AnnParams::AnnParams() {
  // Saturating skyhook: hidden 0 reads body velocity, output negates it.
  w[0 * kInputs + 2] = 0.5;
  w[kHidden * kInputs + kHidden + 0] = -2.0;
}

const std::vector<GainRange>& AnnParams::gain_ranges() {
  static const std::vector<GainRange> r = make_ranges();
  return r;
}

void AnnParams::describe(FieldRegistry& r, const std::string& p) {
  const auto& g = gain_ranges();
  for (int k = 0; k < kWeights; ++k)
    r.number(p + g[static_cast<std::size_t>(k)].key, w[static_cast<std::size_t>(k)], "-", "ANN weight (tuned, [-5, 5])");
  ForceLoopParams::describe(r, p, "output scale and limit of the desired force");
}

std::string AnnParams::validate() const {
  if (auto e = check_gain_ranges(gain_ranges(), gains()); !e.empty()) return e;
  return ForceLoopParams::validate();
}

AnnCoeffs<double> ann_coeffs(const AnnParams& p, const ActuatorParams& model) {
  if (auto e = p.validate(); !e.empty()) throw ConfigError(e);
  AnnCoeffs<double> c{};
  std::copy(p.w.begin(), p.w.end(), c.w);
  c.force_limit = p.force_limit;
  c.loop = ForceLoop(model, p.force_bandwidth, p.force_limit).coeffs();
  return c;
}

std::unique_ptr<Controller> make_ann_controller(const AnnParams& p, const ActuatorParams& model) {
  return std::make_unique<LawController<AnnLaw>>("ann", ann_coeffs(p, model));
}

}  // namespace raisc
