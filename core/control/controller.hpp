#pragma once
// The one controller interface (Drake-style: the configured controller is
// immutable; everything that evolves lives in ControllerState, so one
// controller object is shared by many threads).
//
// A controller is called at its own sample instants with a (possibly noisy)
// Measurement and returns the valve opening U [m]; the simulator holds U
// until the next sample (zero-order hold) and applies the valve limit.
#include <array>
#include <memory>
#include <string>

#include "core/sensor/measurement.hpp"

namespace raisc {

template <class T>
struct StateFeedbackCoeffs;  // state_feedback.hpp

/// Evolving quantities of a controller (integrals, filters, network state).
/// Fixed size so that a run allocates nothing per step.
struct ControllerState {
  static constexpr int kSize = 48;
  std::array<double, kSize> v{};
  /// A discrete mode (RAISC: the index of the gain set in use, in the
  /// classifier's class order), -1 for none.
  int mode = -1;
  /// Per-run state that does not fit in v (the online classifier's frame
  /// buffer and filter); owned by the run, never shared between runs.
  std::shared_ptr<void> ext;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Short type name as used in configs and CSV ("passive", "hosm", ...).
  virtual std::string name() const = 0;
  /// False for the passive car: the actuator is absent from the plant.
  virtual bool uses_actuator() const { return true; }
  /// State at t = 0.
  virtual void reset(ControllerState& s) const { s = ControllerState{}; }
  /// Valve opening U [m] for measurement m; dt is the sample period [s].
  virtual double command(const Measurement& m, double dt, ControllerState& s) const = 0;
  /// A design's discrete mode for traces (RAISC: the gain set in use), -1 if none.
  virtual int mode(const ControllerState&) const { return -1; }
  /// The design's law when it is linear state feedback through the force
  /// loop (skyhook, LQR; state_feedback.hpp), whose command() is exactly
  /// state_feedback_command of these coefficients: the lane simulator then
  /// runs the law in lanes. nullptr for every other design.
  virtual const StateFeedbackCoeffs<double>* state_feedback() const { return nullptr; }
};

/// Spring and damper alone (Table 4 "Passive"): the actuator is absent.
class PassiveController final : public Controller {
 public:
  std::string name() const override { return "passive"; }
  bool uses_actuator() const override { return false; }
  double command(const Measurement&, double, ControllerState&) const override { return 0.0; }
};

/// A fixed valve opening (U = 0 is the closed valve, a stiff hydraulic
/// spring). Used by benchmarks and actuator tests.
class ConstantCommandController final : public Controller {
 public:
  explicit ConstantCommandController(double u) : u_(u) {}
  std::string name() const override { return "constant"; }
  double command(const Measurement&, double, ControllerState&) const override { return u_; }

 private:
  double u_;
};

}  // namespace raisc
