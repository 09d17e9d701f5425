// RAISC's lanes (a lane-flag unit): HOSM-NSTSM's law in lanes (HosmLaw),
// each lane's constants those of the set its own online classifier names.
#include <array>
#include <memory>
#include <optional>

#include "core/control/raisc_controller.hpp"

namespace raisc {

namespace {

template <class W>
class RaiscLanes final : public LawLanes<W> {
 public:
  RaiscLanes(LaneControllers c, double dt) : dt_(dt) {
    std::array<const HosmCoeffs<double>*, L> set{};
    for (std::size_t l = 0; l < L; ++l) {
      r_[l] = static_cast<const RaiscController*>(c[l]);
      mode_[l] = r_[l]->default_mode();
      set[l] = &r_[l]->coeffs_of(mode_[l]);
      // The classifier reads the controller's samples, filtered and decimated
      // to its own rate (OnlineClassifier).
      online_[l].emplace(r_[l]->classifier(), 1.0 / dt, r_[l]->speed());
    }
    c_ = simd::gather<HosmCoeffs, W>(set);
  }

  void command(const LawInput<W>& in, double, W& u) override {
    // Each live lane's classifier reads the accelerations of its input; an
    // ok frame of another class changes that lane's constants. An 'unknown'
    // frame keeps the set in use (current_class is the last ok frame's).
    // The integrals are shared by every set (bumpless switching).
    for (int l = 0; l < L; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      if (!online_[ul] || led_[ul]) continue;
      OnlineClassifier& o = *online_[ul];
      if (o.push(simd::lane(in.wheel_acc, l), simd::lane(in.body_acc, l)) && o.current_class() >= 0) {
        const int m = r_[ul]->mode_of_class(o.current_class());
        if (m != mode_[ul]) simd::set_lane(c_, l, r_[ul]->coeffs_of(m));
        mode_[ul] = m;
      }
    }
    u = HosmLaw::command(c_, in, dt_, s_);
  }
  void stop(int l) override {
    simd::set_lane(s_, l, HosmLaw::State<double>{});
    online_[static_cast<std::size_t>(l)].reset();
  }
  int mode(int l) const override { return mode_[static_cast<std::size_t>(l)]; }
  /// A rear corner with axle_preview takes the front's set (and its own
  /// classifier no longer switches it).
  void lead(int l, int m) override {
    const auto ul = static_cast<std::size_t>(l);
    if (!r_[ul]->axle_preview() || !online_[ul] || m < 0) return;
    led_[ul] = true;
    if (m != mode_[ul]) simd::set_lane(c_, l, r_[ul]->coeffs_of(m));
    mode_[ul] = m;
  }

 private:
  static constexpr int L = simd::kWidth<W>;
  std::array<const RaiscController*, L> r_{};
  std::array<int, L> mode_{};
  std::array<bool, L> led_{};  ///< following the corner ahead (lead)
  std::array<std::optional<OnlineClassifier>, L> online_;
  HosmCoeffs<W> c_;
  HosmLaw::State<W> s_{};
  double dt_;
};

}  // namespace

RAISC_DEFINE_LANES(RaiscController, RaiscLanes)

}  // namespace raisc
