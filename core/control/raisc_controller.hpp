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
  /// Half and full car: the rear corners take the set the front corner on
  /// their track named a wheelbase earlier (LawLanes::lead), so they switch
  /// as they reach the road the front has read; false: each corner its own.
  bool axle_preview = true;

  void describe(FieldRegistry& r, const std::string& prefix);
  std::string validate() const;
};

/// The design `raisc`. Its lanes (raisc_lanes.cpp) run HOSM-NSTSM's law in
/// lanes, each lane's constants those of the set its own classifier (scalar,
/// lane by lane) last named, from the accelerations of that lane's input.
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
  const ClassifierModel& classifier() const { return model_; }
  /// The vehicle speed the classifier is told [m/s] (NaN: not known).
  double speed() const { return speed_; }
  /// The set (an index into the laws) at the start: controller.default_set.
  int default_mode() const { return default_; }
  /// Whether a rear corner follows the front's set (RaiscParams::axle_preview).
  bool axle_preview() const { return axle_preview_; }
  /// The set of the classifier's class k (a class without a set of its own
  /// takes the nearest class's, iso_psd).
  int mode_of_class(int k) const { return law_of_[static_cast<std::size_t>(k)]; }
  /// The HOSM-NSTSM law of set `mode`, its constants.
  const HosmCoeffs<double>& coeffs_of(int mode) const { return laws_[static_cast<std::size_t>(mode)]; }

  RAISC_LANES_OVERRIDES;

 private:
  ClassifierModel model_;
  double speed_;  ///< [m/s], for the classifier
  std::vector<HosmCoeffs<double>> laws_;  ///< one per gain set used
  /// law_of_[k]: the law of the classifier's class k. A pnn model names only
  /// classes with a set; an iso_psd model names A..H, and a class without a
  /// set takes the set of the nearest class that has one (ties: the rougher).
  std::vector<int> law_of_;
  int default_ = 1;  ///< index into laws_
  bool axle_preview_ = true;
};

}  // namespace raisc
