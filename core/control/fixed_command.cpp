#include "core/control/fixed_command.hpp"

namespace raisc {

std::unique_ptr<Controller> make_passive_controller() {
  return std::make_unique<LawController<FixedCommandLaw>>("passive", FixedCommandLaw::Coeffs<double>{0.0}, false);
}

std::unique_ptr<Controller> make_constant_controller(double u) {
  return std::make_unique<LawController<FixedCommandLaw>>("constant", FixedCommandLaw::Coeffs<double>{u});
}

}  // namespace raisc
