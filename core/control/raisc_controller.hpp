#pragma once
// RAISC online (Sect 3.4, 4.3): the HOSM-NSTSM law whose gain set
// C_j = [kappa1 kappa2 beta1 beta2] is chosen from the controller database
// by the road class the classifier names.
//
// The classifier runs inside the loop on the measured signal of its model
// (wheel or body acceleration), fed at the controller's sample rate (an
// integer multiple of the classifier rate), filtered and decimated like a
// recorded signal (OnlineClassifier). At each output instant its class picks
// the set; until the first frame completes the default set is used
// (`controller.default_set`, B). Switching is bumpless in the sense that the
// law's integral states (int sig(sigma2)^(1/gamma3) and int sig(S)^theta) are
// carried over unchanged; the surfaces are recomputed with the new gains at
// the same sample. Misclassifications switch the gains exactly as they
// happen.
#include <memory>
#include <string>
#include <vector>

#include "core/classify/road_classifier.hpp"
#include "core/config/field_registry.hpp"
#include "core/control/gain_set.hpp"
#include "core/control/hosm_nstsm.hpp"

namespace raisc {

struct RaiscParams {
  std::string database;          ///< controller database of hosm sets per class (A, B, C)
  std::string classifier;        ///< road classifier model (train-classifier)
  std::string default_set = "B"; ///< the set before the first frame

  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

class RaiscController final : public Controller {
 public:
  /// One HOSM-NSTSM law per class of `model`, with that class's gain set
  /// of `db` (a hosm database); `hosm` gives the law's exponents and guards.
  /// The files are read by the scenario layer (core/scenario/controller_data.hpp).
  /// Throws ConfigError when a class has no set or a set holds a key that
  /// is not a HOSM-NSTSM gain.
  RaiscController(const RaiscParams& p, const HosmParams& hosm, const VehicleParams& v, const ActuatorParams& a,
                  const ClassifierModel& model, const ControllerDatabase& db,
                  double speed = std::numeric_limits<double>::quiet_NaN());
  std::string name() const override { return "raisc"; }
  void reset(ControllerState& s) const override;
  double command(const Measurement& m, double dt, ControllerState& s) const override;
  int mode(const ControllerState& s) const override { return s.mode; }
  const ClassifierModel& classifier() const { return model_; }
  /// The classifier's part of a sample: feeds it the measured wheel and
  /// body accelerations [m/s^2] at controller period dt [s] and, at an ok
  /// frame, sets s.mode to its class's law. command() is select() and then
  /// the law of s.mode; the lane simulator runs select() lane by lane and the
  /// law (coeffs_of) in lanes.
  void select(double wheel_acc, double body_acc, double dt, ControllerState& s) const;
  /// The HOSM-NSTSM law of mode k (s.mode), its constants.
  const HosmCoeffs<double>& coeffs_of(int mode) const { return laws_[static_cast<std::size_t>(mode)]->coeffs(); }

 private:
  ClassifierModel model_;
  double speed_;  ///< [m/s], for the classifier
  std::vector<std::unique_ptr<HosmNstsmController>> laws_;  ///< one per gain set used
  /// law_of_[k]: the law of the classifier's class k. A pnn model names only
  /// classes with a set; an iso_psd model names A..H, and a class without a
  /// set takes the set of the nearest class that has one (ties: the rougher).
  std::vector<int> law_of_;
  int default_ = 1;  ///< index into laws_
};

}  // namespace raisc
