// The whole-vehicle LQR's lanes (a lane-flag unit): each corner's law reads
// every corner's view (LawLanes::car), forms the design state and commands
// its own corner's force through its force loop.
#include <array>

#include "core/control/car_lqr_controller.hpp"

namespace raisc {

namespace {

template <class W>
class CarLqrLanes final : public LawLanes<W> {
 public:
  CarLqrLanes(LaneControllers c, double) {
    std::array<const ForceLoopCoeffs<double>*, L> loops{};
    const auto* first = static_cast<const CarLqrController*>(c[0]);
    nc_ = first->corners();
    nb_ = first->modes();
    n_ = first->state_size();
    for (std::size_t l = 0; l < L; ++l) {
      const auto* k = static_cast<const CarLqrController*>(c[l]);
      loops[l] = &k->loop();
      for (int i = 0; i < nc_; ++i)
        for (int j = 0; j < n_; ++j) simd::set(k_[static_cast<std::size_t>(i * kMaxState + j)], static_cast<int>(l), k->gain(i, j));
      for (int r = 0; r < nb_; ++r)
        for (int i = 0; i < nc_; ++i) simd::set(p_[static_cast<std::size_t>(r * 4 + i)], static_cast<int>(l), k->projection(r, i));
    }
    loop_ = simd::gather<ForceLoopCoeffs, W>(loops);
  }

  /// The design state x = [d, m, v_b, v_w] of car_lqr.hpp from the corners'
  /// views, and this corner's F = -K_self x.
  void car(std::span<const LawInput<W>> v, int self) override {
    W x[kMaxState];
    for (int i = 0; i < nc_; ++i) x[i] = v[static_cast<std::size_t>(i)].stroke;
    for (int r = 0; r < nb_; ++r) {
      W m{}, vb{};
      for (int i = 0; i < nc_; ++i) {
        const LawInput<W>& c = v[static_cast<std::size_t>(i)];
        const W p = p_[static_cast<std::size_t>(r * 4 + i)];
        m = m + p * (c.stroke + c.tire_deflection);
        vb = vb + p * c.body_vel;
      }
      x[nc_ + r] = m;
      x[nc_ + nb_ + r] = vb;
    }
    for (int i = 0; i < nc_; ++i) x[nc_ + 2 * nb_ + i] = v[static_cast<std::size_t>(i)].wheel_vel;
    W f{};
    for (int j = 0; j < n_; ++j) f = f + k_[static_cast<std::size_t>(self * kMaxState + j)] * x[j];
    f_ = W{} - f;
  }
  void command(const LawInput<W>& in, double, W& u) override { u = force_loop_command(loop_, in.force, in.stroke_rate, f_); }

 private:
  static constexpr int L = simd::kWidth<W>;
  static constexpr int kMaxState = 2 * 4 + 2 * 3;  ///< the full car's design state
  std::array<W, 4 * kMaxState> k_{};  ///< K by corner row
  std::array<W, 3 * 4> p_{};          ///< P by mode row
  ForceLoopCoeffs<W> loop_;
  W f_{};
  int nc_ = 0, nb_ = 0, n_ = 0;
};

}  // namespace

RAISC_DEFINE_LANES(CarLqrController, CarLqrLanes)

}  // namespace raisc
