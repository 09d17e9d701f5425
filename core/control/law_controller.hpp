#pragma once
// A design whose law is a template over the number type (control_law.hpp):
//
//   struct FooLaw {
//     template <class T> struct Coeffs { T ...; };   // only T members
//     template <class T> struct State { T ...; };    // only T members, or empty
//     template <class T>
//     static T command(const Coeffs<T>& c, const LawInput<T>& in, double dt, State<T>& s);
//   };
//
// LawController<FooLaw> holds one run's Coeffs<double>; a lane group gathers
// its lanes' constants into Coeffs<W> and runs FooLaw::command on them, so a
// lane and a run alone compute the same bits. The members that touch W are
// instantiated once, in the design's own translation unit (built with the
// lane flags): its header says RAISC_EXTERN_LAW(FooLaw), its .cpp
// RAISC_INSTANTIATE_LAW(FooLaw).
#include <array>
#include <string>
#include <type_traits>
#include <utility>

#include "core/control/controller.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

/// The laws of a lane group of LawController<Law>.
template <class Law, class W>
class LawGroup final : public LawLanes<W> {
 public:
  using Coeffs = typename Law::template Coeffs<W>;
  using State = typename Law::template State<W>;
  LawGroup(const Coeffs& c, double dt) : c_(c), dt_(dt) {}
  void command(const LawInput<W>& in, double, W& u) override { u = Law::command(c_, in, dt_, s_); }
  void stop(int l) override {
    if constexpr (!std::is_empty_v<State>) simd::set_lane(s_, l, typename Law::template State<double>{});
  }

 private:
  Coeffs c_;
  State s_{};
  double dt_;
};

template <class Law>
class LawController final : public Controller {
 public:
  using Coeffs = typename Law::template Coeffs<double>;
  /// name: the design's type name; actuator: false for the passive car.
  LawController(std::string name, const Coeffs& c, bool actuator = true)
      : name_(std::move(name)), c_(c), actuator_(actuator) {}
  std::string name() const override { return name_; }
  bool uses_actuator() const override { return actuator_; }

  std::unique_ptr<LawLanes<double>> lanes(LaneControllers c, double dt, Width<double>) const override {
    return group<double>(c, dt);
  }
  std::unique_ptr<LawLanes<simd::Vec>> lanes(LaneControllers c, double dt, Width<simd::Vec>) const override {
    return group<simd::Vec>(c, dt);
  }
  std::unique_ptr<LawLanes<simd::PairVec>> lanes(LaneControllers c, double dt, Width<simd::PairVec>) const override {
    return group<simd::PairVec>(c, dt);
  }
  std::unique_ptr<LawLanes<simd::TripleVec>> lanes(LaneControllers c, double dt,
                                                   Width<simd::TripleVec>) const override {
    return group<simd::TripleVec>(c, dt);
  }

 private:
  template <class W>
  std::unique_ptr<LawLanes<W>> group(LaneControllers c, double dt) const {
    constexpr int L = simd::kWidth<W>;
    std::array<const Coeffs*, L> every{};
    // Every lane's controller has this law type (the loop groups by it).
    for (std::size_t l = 0; l < L; ++l) every[l] = &static_cast<const LawController&>(*c[l]).c_;
    return std::make_unique<LawGroup<Law, W>>(simd::gather<Law::template Coeffs, W>(every), dt);
  }

  std::string name_;
  Coeffs c_;
  bool actuator_;
};

}  // namespace raisc

/// In a design's header: its lane members are built in its own .cpp only.
#define RAISC_EXTERN_LAW(Law) extern template class raisc::LawController<Law>
/// In the design's .cpp (a lane-flag translation unit): builds them.
#define RAISC_INSTANTIATE_LAW(Law) template class raisc::LawController<Law>
