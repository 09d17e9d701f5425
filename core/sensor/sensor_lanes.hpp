#pragma once
// A lane group's realistic sensors in lanes: one scenario per
// lane, every lane with the same channels (SensorChannel ==), so the same
// delays and own rates: every lane's channel takes a new reading at the
// same samples. The arithmetic is the bank's own (sensor_law.hpp,
// SensorTrack::step: the delay line, the low-pass, the hold), the
// draws each lane's own bank's stream continued in lanes (NormalLanes:
// Boost's ziggurat, the same doubles) in the bank's order (channel by
// channel, those with noise, at their new readings), so lane l's readings
// are bit for bit what its SensorBank::sample would have returned.
#include <array>
#include <utility>

#include "core/random/normal_lanes.hpp"
#include "core/sensor/sensor_law.hpp"
#include "core/sensor/sensor_suite.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

template <class W, int L>
class SensorLanes {
 public:
  static constexpr int kChannels = 4;  ///< SensorSuite::channels()' order

  /// suite: the lanes' common channels; area: each lane's piston area
  /// [m^2]; banks: each lane's sensor bank, not yet drawn from (its noise
  /// stream is continued here).
  SensorLanes(const SensorSuite& suite, double control_period, W area, const std::array<SensorBank*, L>& banks)
      : area_(area), normals_(streams(banks)) {
    const auto ch = suite.channels();
    for (int i = 0; i < kChannels; ++i) {
      ch_[i] = *ch[static_cast<std::size_t>(i)];
      track_[i] = SensorTrack<W>(ch_[i], control_period);
    }
  }

  /// Whether the lanes' sensors can run here: the same channels in every
  /// lane, each with its bank.
  static bool applies(const std::array<const SensorSuite*, L>& suites, const std::array<SensorBank*, L>& banks) {
    for (int l = 0; l < L; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      if (!banks[ul]) return false;
      const auto a = suites[0]->channels(), b = suites[ul]->channels();
      for (std::size_t i = 0; i < a.size(); ++i)
        if (!(*a[i] == *b[i])) return false;
    }
    return true;
  }

  /// The readings (body_acc, wheel_acc, stroke [SI], force = P_L A_p [N];
  /// 0 for a channel not fitted) from the true values. Every lane draws (a
  /// finished lane's draws are never read: its stream is its own).
  void sample(W body_acc, W wheel_acc, W stroke, W force, W out[kChannels]) {
    const W truth[kChannels] = {body_acc, wheel_acc, stroke, load_pressure_of_force(force, area_)};
    for (int i = 0; i < kChannels; ++i) {
      const SensorChannel& c = ch_[i];
      if (!c.fitted) {
        out[i] = W{};
        continue;
      }
      out[i] = track_[i].step(c, truth[i], [this] { return normals_.next(); });
    }
    out[3] = force_of_load_pressure(out[3], area_);
  }

 private:
  SensorChannel ch_[kChannels];
  SensorTrack<W> track_[kChannels];
  static std::array<Rng, L> streams(const std::array<SensorBank*, L>& banks) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<Rng, L>{banks[I]->normal_stream()...};
    }(std::make_index_sequence<L>{});
  }

  W area_;
  NormalLanes<W, L> normals_;
};

}  // namespace raisc
