#pragma once
// Standard normal draws for a lane group: lane l gives exactly the
// doubles boost::random::normal_distribution<double>{} would draw from lane
// l's own Rng (the sensor bank's noise, SensorBank::Normals), in order.
//
// Boost's ziggurat (boost/random/normal_distribution.hpp, 128 layers) takes
// one 64-bit word u per attempt (generate_int_float_pair<double, 8> for a
// 64-bit engine): the bucket u & 0xff (its low bit the sign s = +-1, the
// rest the layer i) and r = double((u with bit 11 cleared) >> 8) 2^-56;
// x = r X_i is accepted at once when x < X_{i+1} (97 % of attempts), and the
// draw is then (x s) sigma + mean = (x s) 1 + 0. Here every lane's word and
// that first test run in lanes (xoshiro256** in 64-bit lanes, the 56-bit
// conversion exact as two 32-bit halves); a lane not accepted at once is
// rewound to its state before the word and given Boost's own draw from
// there (its rejection steps, its tail), so each lane's stream stays
// Boost's exactly. tests/lane_simulator_test.cpp checks it draw by draw.
#include <array>
#include <cstdint>

#include <boost/random/normal_distribution.hpp>

#include "core/random/rng.hpp"
#include "core/simd/lanes.hpp"

namespace raisc {

template <class W, int L>
class NormalLanes {
 public:
  /// Lane l continues streams[l] from its present state.
  explicit NormalLanes(const std::array<Rng, L>& streams) {
    for (int l = 0; l < L; ++l) {
      const auto st = streams[static_cast<std::size_t>(l)].state();
      for (int k = 0; k < 4; ++k) s_[k][l] = st[static_cast<std::size_t>(k)];
      only_[l] = U{};
      only_[l][l] = ~std::uint64_t{0};
    }
  }

  /// Every lane's next draw.
  W next() {
    if (i_ == kBlock) refill();
    return block_[i_++];
  }

 private:
  using U = simd::detail::UInt<W>;
  static constexpr int kBlock = 32;  ///< draws made ahead per lane (no draw depends on a reading)

  static U rotl(U x, int k) { return (x << k) | (x >> (64 - k)); }

  /// One xoshiro256** step of every lane (Rng::next_u64; x 5 and x 9 as
  /// shifts and adds, the same words mod 2^64).
  U next_word() {
    const U a = s_[1] + (s_[1] << 2);  // s_1 5
    const U b = rotl(a, 7);
    const U result = b + (b << 3);     // 9
    const U t = s_[1] << 17;
    s_[2] = s_[2] ^ s_[0];
    s_[3] = s_[3] ^ s_[1];
    s_[1] = s_[1] ^ s_[2];
    s_[0] = s_[0] ^ s_[3];
    s_[2] = s_[2] ^ t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// An exact double of a word below 2^56: its 32-bit halves exactly (the
  /// 2^52 exponent trick), then one rounding of hi 2^32 + lo, as the
  /// scalar conversion rounds.
  static W to_double(U v) {
    const U exponent = U{} + std::uint64_t{0x4330000000000000};
    const W hi = simd::detail::from_word_bits((v >> 32) | exponent, W{}) - 0x1p52;
    const W lo = simd::detail::from_word_bits((v & std::uint64_t{0xffffffff}) | exponent, W{}) - 0x1p52;
    return hi * 0x1p32 + lo;
  }

  void refill() {
    const double* x_table = boost::random::detail::normal_table<double>::table_x;
    for (int k = 0; k < kBlock; ++k) {
      const U before[4] = {s_[0], s_[1], s_[2], s_[3]};
      const U u = next_word();
      const W r = to_double((u & ~(std::uint64_t{1} << 11)) >> 8) * 0x1p-56;
      const U layer = (u & std::uint64_t{0xff}) >> 1;
      const W xi = simd::gather(x_table, layer, W{}), xi1 = simd::gather(x_table + 1, layer, W{});
      const W sign = simd::select((u & std::uint64_t{1}) != std::uint64_t{0}, W{} + 1.0, W{} - 1.0);
      const W x = r * xi;
      const auto ok = x < xi1;
      W z = (x * sign) * 1.0 + 0.0;
      if (simd::any(~ok)) {
        // The lane's new state words and draw are blended in with its lane
        // mask (in registers): written lane by lane into memory, a vector
        // costs a store-forwarding stall when next read whole, and copying
        // the states through arrays (memcpy: rep movs) cost more than the
        // fast path.
        for (int l = 0; l < L; ++l) {
          if (ok[l]) continue;
          Rng rng = Rng::from_state({before[0][l], before[1][l], before[2][l], before[3][l]});
          const double draw = boost::random::normal_distribution<double>{}(rng);
          const auto st = rng.state();
          const U m = only_[l];
          for (int j = 0; j < 4; ++j) s_[j] = (s_[j] & ~m) | ((U{} + st[static_cast<std::size_t>(j)]) & m);
          const auto mb = simd::detail::bits(simd::detail::from_word_bits(m, W{}));  // the same mask, signed words
          z = simd::detail::from_bits((simd::detail::bits(z) & ~mb) | (simd::detail::bits(W{} + draw) & mb), W{});
        }
      }
      block_[k] = z;
    }
    i_ = 0;
  }

  U s_[4];
  U only_[L];  ///< only_[l]: every bit of lane l set, the other lanes 0
  W block_[kBlock];
  int i_ = kBlock;
};

}  // namespace raisc
