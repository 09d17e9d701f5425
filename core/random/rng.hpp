#pragma once
// Deterministic random numbers for raisc.
//
// Every random draw in raisc comes from an Rng seeded from a recorded 64-bit
// seed. The generator (xoshiro256**) and the distributions are implemented
// here, not taken from <random>, because the standard library's
// distributions are implementation-defined: the same seed must give the same
// road and the same sensor noise on every compiler and every thread count.
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace raisc {

/// SplitMix64 step: used to expand one seed into generator state and to
/// derive independent child seeds.
inline std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A child seed for a named purpose (e.g. "road", "sensor") or an index
/// (e.g. the k-th realisation). Stable across versions: results cite it.
inline std::uint64_t derive_seed(std::uint64_t parent, std::string_view purpose,
                                 std::uint64_t index = 0) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of the purpose
  for (char c : purpose) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  std::uint64_t s = parent ^ h;
  splitmix64(s);
  s ^= index * 0xD6E8FEB86659FD93ULL;
  return splitmix64(s);
}

/// xoshiro256** pseudo-random generator with portable uniform and normal
/// draws.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& w : s_) w = splitmix64(s);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// The generator's state (xoshiro256**'s four words), and a generator
  /// from one: how the sensors in lanes carry each lane's stream
  /// (core/random/normal_lanes.hpp). The Box-Muller cache is not part of it.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  static Rng from_state(const std::array<std::uint64_t, 4>& s) {
    Rng r(0);
    for (int i = 0; i < 4; ++i) r.s_[i] = s[static_cast<std::size_t>(i)];
    return r;
  }

  /// UniformRandomBitGenerator, for Boost.Random's distributions (the
  /// sensor bank's ziggurat normal).
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return next_u64(); }

  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal by the Box-Muller transform (one value per call; the
  /// second is cached so the stream is fixed by the seed alone).
  double normal() {
    if (has_cached_) {
      has_cached_ = false;
      return cached_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    cached_ = r * std::sin(a);
    has_cached_ = true;
    return r * std::cos(a);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double cached_ = 0.0;
  bool has_cached_ = false;
};

}  // namespace raisc
