#pragma once
// The two designs with a fixed valve opening: the passive car (Table 4
// "Passive": spring and damper alone, the actuator absent from the plant)
// and a constant opening U for the whole run (U = 0 is the closed valve, a
// stiff hydraulic spring; actuator tests and benchmarks).
#include <memory>

#include "core/control/law_controller.hpp"

namespace raisc {

/// U = u whatever the car does.
struct FixedCommandLaw {
  template <class T>
  struct Coeffs {
    T u;  ///< valve opening [m]
  };
  template <class T>
  struct State {};
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>&, double, State<T>&) {
    return c.u;
  }
};

/// The design `passive`: no actuator.
std::unique_ptr<Controller> make_passive_controller();
/// The design `constant`: U = u [m] held for the whole run.
std::unique_ptr<Controller> make_constant_controller(double u);

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::FixedCommandLaw);
