#pragma once
// The preview LQ's controller (preview_lqr.hpp designs it): the LQR's state
// feedback and force loop, and the feedforward weights on the previewed
// heights. No Eigen type here: the class crosses into its lanes' unit
// (preview_lqr_lanes.cpp, built with the lane flags), where Eigen's
// alignment differs.
#include <string>
#include <utility>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/state_feedback.hpp"

namespace raisc {

/// The law: the LQR's state feedback (state_feedback.hpp) plus the
/// feedforward on the previewed ring (LawLanes::preview), through the force loop.
class PreviewLqrController final : public Controller {
 public:
  PreviewLqrController(const StateFeedbackCoeffs<double>& law, std::vector<double> weights)
      : law_(law), weights_(std::move(weights)) {}
  std::string name() const override { return "lqr"; }
  const StateFeedbackCoeffs<double>& law() const { return law_; }
  const std::vector<double>& weights() const { return weights_; }
  RAISC_LANES_OVERRIDES;

 private:
  StateFeedbackCoeffs<double> law_;
  std::vector<double> weights_;
};

}  // namespace raisc
