#pragma once
// ANN baseline (the paper's ref [10] family): a fixed-architecture
// feed-forward network whose weights are tuned by the same optimiser as the
// other designs (no training data, no back-propagation: the closed-loop
// objective is the loss). The law (the 4-4-1 tanh network, its inputs'
// scales and the force loop) is written once in ann_law.hpp. 25 weights,
// each in [-5, 5]. The default weights make the network a saturating
// skyhook (F_d ~ -1500 tanh(0.5 xb'/0.2)).
#include <array>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/control/ann_law.hpp"
#include "core/control/controller.hpp"
#include "core/control/gain_range.hpp"

namespace raisc {

struct AnnParams {
  static constexpr int kInputs = AnnShape::kInputs;
  static constexpr int kHidden = AnnShape::kHidden;
  static constexpr int kWeights = AnnShape::kWeights;
  /// Layout: w_h (row-major hidden x input), b_h, w_o, b_o (AnnShape).
  std::array<double, kWeights> w{};
  double force_bandwidth = 300.0;  ///< k_f of the force loop [1/s]
  double force_limit = 1500.0;     ///< output scale and |F_d| limit [N]

  AnnParams();
  static const std::vector<GainRange>& gain_ranges();
  std::vector<double> gains() const { return {w.begin(), w.end()}; }
  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

class AnnController final : public Controller {
 public:
  AnnController(const AnnParams& p, const ActuatorParams& model);
  std::string name() const override { return "ann"; }
  double command(const Measurement& m, double dt, ControllerState& s) const override;
  /// The network's desired force for a measurement [N].
  double desired_force(const Measurement& m) const;
  /// The law's constants (the lane simulator runs it in lanes).
  const AnnCoeffs<double>& coeffs() const { return c_; }

 private:
  AnnCoeffs<double> c_;
};

}  // namespace raisc
