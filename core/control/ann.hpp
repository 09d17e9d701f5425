#pragma once
// ANN baseline (the paper's ref [10] family): a fixed-architecture
// feed-forward network whose weights are tuned by the same optimiser as the
// other designs (no training data, no back-propagation: the closed-loop
// objective is the loss). The law (the 4-4-1 tanh network, its inputs'
// scales and the force loop) is written once in ann_law.hpp. 25 weights,
// each in [-5, 5]. The default weights make the network a saturating
// skyhook (F_d ~ -1500 tanh(0.5 xb'/0.2)).
#include <array>
#include <memory>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/ann_law.hpp"
#include "core/control/law_controller.hpp"
#include "core/control/gain_range.hpp"

namespace raisc {

struct AnnParams : ForceLoopParams {
  static constexpr int kInputs = AnnShape::kInputs;
  static constexpr int kHidden = AnnShape::kHidden;
  static constexpr int kWeights = AnnShape::kWeights;
  /// Layout: w_h (row-major hidden x input), b_h, w_o, b_o (AnnShape).
  std::array<double, kWeights> w{};

  AnnParams();
  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {w.begin(), w.end()}; }
  /// Sets the tuned weights in gains()' order (the tuner writes them here).
  void set_gains(const std::vector<double>& x) { std::copy(x.begin(), x.begin() + kWeights, w.begin()); }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The law as the loop runs it (law_controller.hpp, ann_law.hpp): no state.
struct AnnLaw {
  template <class T>
  using Coeffs = AnnCoeffs<T>;
  template <class T>
  struct State {};
  template <class T>
  RAISC_KERNEL static T command(const Coeffs<T>& c, const LawInput<T>& in, double, State<T>&) {
    return ann_command(c, in.stroke, in.stroke_rate, in.force, in.body_vel, in.wheel_vel);
  }
};

/// The law's constants for p on the design model's actuator; throws ConfigError for invalid p.
AnnCoeffs<double> ann_coeffs(const AnnParams& p, const ActuatorParams& model);
/// The design `ann`.
std::unique_ptr<Controller> make_ann_controller(const AnnParams& p, const ActuatorParams& model);

}  // namespace raisc

RAISC_EXTERN_LAW(raisc::AnnLaw);
