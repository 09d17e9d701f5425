#pragma once
// The one controller interface (Drake-style: the configured controller is
// immutable; everything that evolves lives in the state its law owns,
// control_law.hpp, so one controller object is shared by many threads).
//
// A controller's law is called at its own sample instants with what the
// controller sees (possibly noisy or estimated) and returns the valve
// opening U [m]; the loop holds U until the next sample (zero-order hold)
// and applies the valve limit. A design gives its law for every number type
// the loop runs (Controller::lanes); a design written as a template law is a
// LawController (law_controller.hpp) and gets all of them from one template.
#include <memory>
#include <string>
#include <typeinfo>

#include "core/control/control_law.hpp"

namespace raisc {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Short type name as used in configs and CSV ("passive", "hosm", ...).
  virtual std::string name() const = 0;
  /// False for the passive car: the actuator is absent from the plant.
  virtual bool uses_actuator() const { return true; }
  /// The law's identity: lanes of one group have equal law types, and the
  /// group's law is built by its first lane's lanes().
  virtual const std::type_info& law_type() const { return typeid(*this); }
  /// The laws of a lane group, one lane per controller of `c` (each of this
  /// law type; c[0] may be this), sampled every dt [s], from their initial
  /// state. One per number type of the loop.
  virtual std::unique_ptr<LawLanes<double>> lanes(LaneControllers c, double dt, Width<double>) const = 0;
  virtual std::unique_ptr<LawLanes<simd::Vec>> lanes(LaneControllers c, double dt, Width<simd::Vec>) const = 0;
  virtual std::unique_ptr<LawLanes<simd::PairVec>> lanes(LaneControllers c, double dt, Width<simd::PairVec>) const = 0;
  virtual std::unique_ptr<LawLanes<simd::TripleVec>> lanes(LaneControllers c, double dt,
                                                           Width<simd::TripleVec>) const = 0;
};

/// In a class derived from Controller: the four lanes() overrides, defined
/// in a lane-flag unit by RAISC_DEFINE_LANES.
#define RAISC_LANES_OVERRIDES                                                                                        \
  std::unique_ptr<::raisc::LawLanes<double>> lanes(::raisc::LaneControllers c, double dt,                           \
                                                   ::raisc::Width<double>) const override;                           \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::Vec>> lanes(::raisc::LaneControllers c, double dt,               \
                                                               ::raisc::Width<::raisc::simd::Vec>) const override;   \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::PairVec>> lanes(                                                 \
      ::raisc::LaneControllers c, double dt, ::raisc::Width<::raisc::simd::PairVec>) const override;                 \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::TripleVec>> lanes(                                               \
      ::raisc::LaneControllers c, double dt, ::raisc::Width<::raisc::simd::TripleVec>) const override

/// Defines them: each builds Group<W>(c, dt), Group a class template over the
/// number type deriving from LawLanes<W>.
#define RAISC_DEFINE_LANES(Class, Group)                                                                            \
  std::unique_ptr<::raisc::LawLanes<double>> Class::lanes(::raisc::LaneControllers c, double dt,                    \
                                                          ::raisc::Width<double>) const {                           \
    return std::make_unique<Group<double>>(c, dt);                                                                   \
  }                                                                                                                  \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::Vec>> Class::lanes(::raisc::LaneControllers c, double dt,        \
                                                                      ::raisc::Width<::raisc::simd::Vec>) const {   \
    return std::make_unique<Group<::raisc::simd::Vec>>(c, dt);                                                       \
  }                                                                                                                  \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::PairVec>> Class::lanes(                                          \
      ::raisc::LaneControllers c, double dt, ::raisc::Width<::raisc::simd::PairVec>) const {                         \
    return std::make_unique<Group<::raisc::simd::PairVec>>(c, dt);                                                   \
  }                                                                                                                  \
  std::unique_ptr<::raisc::LawLanes<::raisc::simd::TripleVec>> Class::lanes(                                        \
      ::raisc::LaneControllers c, double dt, ::raisc::Width<::raisc::simd::TripleVec>) const {                       \
    return std::make_unique<Group<::raisc::simd::TripleVec>>(c, dt);                                                 \
  }

/// A design written as a scalar function of one run's input (tests,
/// prototypes): each lane calls its own controller's command, lane by lane.
/// Keeps no state of its own between samples; a design with a state is a
/// LawController.
class ScalarController : public Controller {
 public:
  /// U [m] at time t [s] for input in, sampled every dt [s].
  virtual double command(const LawInput<double>& in, double t, double dt) const = 0;

  RAISC_LANES_OVERRIDES;
};

}  // namespace raisc
