#pragma once
// Hybrid skyhook-groundhook control (Ahmadian & Pare's hybrid of Karnopp's
// skyhook and Valasek's groundhook, a standard baseline of the field),
// realised through the inner force loop (force_loop.hpp):
//
//   F_d = -G [alpha xb' - (1 - alpha) xw']                              [N]
//
// F_a pushes the body up and the wheel down (eq 1), so -G alpha xb' is a
// damper from the body to the inertial sky and +G (1 - alpha) xw' on F_a is
// a damper from the wheel to the ground (the wheel feels -F_a). alpha = 1 is
// pure skyhook (comfort), alpha = 0 pure groundhook (road holding); G [N s/m]
// and alpha are tuned. Needs the body and wheel velocity as measurements.
#include <memory>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/force_loop.hpp"
#include "core/control/gain_range.hpp"
#include "core/control/law_controller.hpp"
#include "core/model/actuator_params.hpp"

namespace raisc {

struct HybridHookParams : ForceLoopParams {
  double gain = 3000.0;            ///< G [N s/m], tuned
  double alpha = 0.8;              ///< blend, 1 = skyhook, 0 = groundhook [-], tuned

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {gain, alpha}; }
  /// Sets the tuned gains in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { gain = x[0]; alpha = x[1]; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The law, once over the number type (law_controller.hpp): no state.
struct HybridHookLaw {
  template <class T>
  struct Coeffs {
    T g_sky, g_ground;  ///< G alpha, G (1 - alpha) [N s/m]
    ForceLoopCoeffs<T> loop;
  };
  template <class T>
  struct State {};
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>& in, double, State<T>&) {
    const T fd = c.g_ground * in.wheel_vel - c.g_sky * in.body_vel;
    return force_loop_command(c.loop, in.force, in.stroke_rate, fd);
  }
};

/// The design `hybrid`. Throws ConfigError for invalid p.
std::unique_ptr<Controller> make_hybrid_hook_controller(const HybridHookParams& p, const ActuatorParams& model);

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::HybridHookLaw);
