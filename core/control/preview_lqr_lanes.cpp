// The preview LQ's lanes (a lane-flag unit): F_d = -K z - sum_j c_j x_j
// (preview_lqr.hpp) through the force loop, the heights from the loop's buffer.
#include <array>
#include <cstddef>
#include <vector>

#include "core/control/preview_lqr_controller.hpp"

namespace raisc {

namespace {

template <class W>
class PreviewLqrLanes final : public LawLanes<W> {
 public:
  PreviewLqrLanes(LaneControllers c, double) {
    std::array<const StateFeedbackCoeffs<double>*, L> laws{};
    const auto* first = static_cast<const PreviewLqrController*>(c[0]);
    weights_.resize(first->weights().size());
    for (std::size_t l = 0; l < L; ++l) {
      const auto* k = static_cast<const PreviewLqrController*>(c[l]);
      laws[l] = &k->law();
      // Every lane's buffer has as many points (lane_compatible).
      for (std::size_t j = 0; j < weights_.size(); ++j) simd::set(weights_[j], static_cast<int>(l), k->weights().at(j));
    }
    law_ = simd::gather<StateFeedbackCoeffs, W>(laws);
  }

  /// The feedforward sum_j c_j x_j, held until the next preview.
  void preview(const W* x, int count) override {
    if (static_cast<std::size_t>(count) != weights_.size()) return;  // not this design's buffer
    // Four partial sums by j mod 4 (four chains of adds instead of one; a
    // run alone and a lane add in this same order).
    const std::size_t n = weights_.size();
    const W* c = weights_.data();
    W a0{}, a1{}, a2{}, a3{};
    std::size_t j = 0;
    for (; j + 4 <= n; j += 4) {
      a0 = a0 + c[j] * x[j];
      a1 = a1 + c[j + 1] * x[j + 1];
      a2 = a2 + c[j + 2] * x[j + 2];
      a3 = a3 + c[j + 3] * x[j + 3];
    }
    for (; j < n; ++j) a0 = a0 + c[j] * x[j];
    ff_ = (a0 + a1) + (a2 + a3);
  }

  void stop(int l) override { simd::set(ff_, l, 0.0); }

  void command(const LawInput<W>& in, double, W& u) override {
    const W ff = ff_;
    const W fd = state_feedback_force(law_, in.stroke, in.body_vel, in.tire_deflection, in.wheel_vel) - ff;
    u = force_loop_command(law_.loop, in.force, in.stroke_rate, fd);
  }

 private:
  static constexpr int L = simd::kWidth<W>;
  StateFeedbackCoeffs<W> law_;
  std::vector<W> weights_;
  W ff_{};
};

}  // namespace

RAISC_DEFINE_LANES(PreviewLqrController, PreviewLqrLanes)

}  // namespace raisc
