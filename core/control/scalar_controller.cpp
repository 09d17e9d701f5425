#include <array>

#include "core/control/controller.hpp"

namespace raisc {

namespace {

/// Each lane's own controller called with its lane of the input.
template <class W>
class ScalarLanes final : public LawLanes<W> {
 public:
  ScalarLanes(LaneControllers c, double dt) : dt_(dt) {
    for (int l = 0; l < L; ++l) c_[static_cast<std::size_t>(l)] = static_cast<const ScalarController*>(c[static_cast<std::size_t>(l)]);
    live_.fill(true);
  }
  void command(const LawInput<W>& in, double t, W& u) override {
    u = W{};
    for (int l = 0; l < L; ++l) {
      if (!live_[static_cast<std::size_t>(l)]) continue;
      const LawInput<double> one = simd::lane_of<LawInput, W>(in, l);
      simd::set(u, l, c_[static_cast<std::size_t>(l)]->command(one, t, dt_));
    }
  }
  void stop(int l) override { live_[static_cast<std::size_t>(l)] = false; }

 private:
  static constexpr int L = simd::kWidth<W>;
  std::array<const ScalarController*, L> c_{};
  std::array<bool, L> live_{};
  double dt_;
};

}  // namespace

RAISC_DEFINE_LANES(ScalarController, ScalarLanes)

}  // namespace raisc
