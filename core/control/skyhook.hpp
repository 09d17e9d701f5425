#pragma once
// Skyhook (Karnopp): a damper to the inertial "sky" on the body,
//   F_d = -(c_sky xb' + c_ground xw')   (groundhook term optional, default 0)
// on top of the passive spring and damper, realised by the inner force loop
// (force_loop.hpp): the linear state feedback of state_feedback.hpp with
// k = (0, c_sky, 0, c_ground). Needs the body (and wheel) velocity as
// measurements.
#include <memory>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/state_feedback.hpp"
#include "core/control/gain_range.hpp"

namespace raisc {

struct SkyhookParams : ForceLoopParams {
  double c_sky = 2500.0;      ///< [N s/m], tuned, range [0, 20000]
  double c_ground = 0.0;      ///< [N s/m], tuned, range [0, 5000]

  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {c_sky, c_ground}; }
  /// Sets the tuned gains in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { c_sky = x[0]; c_ground = x[1]; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The design `skyhook`: StateFeedbackLaw with k = (0, c_sky, 0, c_ground).
/// Throws ConfigError for invalid p.
std::unique_ptr<Controller> make_skyhook_controller(const SkyhookParams& p, const ActuatorParams& model);

}  // namespace raisc
