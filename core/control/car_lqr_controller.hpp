#pragma once
// The whole-vehicle LQR's controller (car_lqr.hpp designs it): its gain K
// (corners x design state, car_lqr.hpp's x) and the modal projection P
// (modes x corners), row-major, and its force loop. No Eigen type here: the
// class crosses into its lanes' unit (car_lqr_lanes.cpp, built with the
// lane flags), where Eigen's alignment differs.
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/force_loop.hpp"

namespace raisc {

/// Every corner's law reads the whole car (LawLanes::car) and commands its
/// own corner's force F_i = -K_i x through its force loop.
class CarLqrController final : public Controller {
 public:
  CarLqrController(int corners, int modes, std::vector<double> k, std::vector<double> p, const ForceLoopCoeffs<double>& loop)
      : corners_(corners), modes_(modes), k_(std::move(k)), p_(std::move(p)), loop_(loop) {}
  std::string name() const override { return "car_lqr"; }
  int corners() const { return corners_; }
  int modes() const { return modes_; }
  int state_size() const { return 2 * corners_ + 2 * modes_; }
  /// K(i, j): corner i's force per design state j [N per unit].
  double gain(int i, int j) const { return k_[static_cast<std::size_t>(i * state_size() + j)]; }
  /// P(r, i): mode r per corner i.
  double projection(int r, int i) const { return p_[static_cast<std::size_t>(r * corners_ + i)]; }
  const ForceLoopCoeffs<double>& loop() const { return loop_; }
  RAISC_LANES_OVERRIDES;

 private:
  int corners_, modes_;
  std::vector<double> k_, p_;
  ForceLoopCoeffs<double> loop_;
};

}  // namespace raisc
