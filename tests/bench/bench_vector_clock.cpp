// Benchmark: what a 512-bit kernel called from scalar code costs beyond its
// own work (the reason the Kalman filter's step uses simd::Vec2, lanes.hpp).
// A chain of 300 dependent scalar multiply-adds, then one small kernel of
// 20 multiply-adds on 8 doubles, 300 000 times: without a kernel, with it in
// 512-bit vectors (AVX-512F, when the CPU has it) and with the same work in
// 128-bit vectors; the three interleaved, six rounds. On an AVX-512 Xeon the
// 512-bit kernel keeps the core at its lower vector clock, and the scalar
// chain beside it slows down.
//   build/bench_vector_clock
#include <chrono>
#include <cstdio>
#include <cstring>

namespace {
using V8 = double __attribute__((vector_size(64)));
using V2 = double __attribute__((vector_size(16)));

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
[[gnu::noinline, gnu::target("avx512f")]] void kernel512(double* x) {
  V8 a;
  std::memcpy(&a, x, sizeof a);
  for (int i = 0; i < 20; ++i) a = a * 1.0000001 + 1e-9;
  std::memcpy(x, &a, sizeof a);
}
#pragma GCC diagnostic pop
[[gnu::noinline]] void kernel128(double* x) {
  V2 a[4];
  std::memcpy(a, x, sizeof a);
  for (int i = 0; i < 20; ++i)
    for (auto& v : a) v = v * 1.0000001 + 1e-9;
  std::memcpy(x, a, sizeof a);
}
[[gnu::noinline]] double scalar_chain(double b) {
  for (int i = 0; i < 300; ++i) b = b * 1.0000001 + 1e-9;
  return b;
}
}  // namespace

int main() {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f");
  alignas(64) double x[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  double b = 1.0;
  const char* names[] = {"scalar chain alone", "+ 512-bit kernel", "+ 128-bit kernel"};
  double best[3] = {1e300, 1e300, 1e300};
  for (int round = 0; round < 6; ++round)
    for (int mode = 0; mode < 3; ++mode) {
      if (mode == 1 && !avx512) continue;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < 300000; ++i) {
        b = scalar_chain(b);
        if (mode == 1) kernel512(x);
        if (mode == 2) kernel128(x);
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (t < best[mode]) best[mode] = t;
    }
  for (int mode = 0; mode < 3; ++mode) {
    if (mode == 1 && !avx512) {
      std::printf("%-20s: this CPU has no AVX-512F\n", names[mode]);
      continue;
    }
    std::printf("%-20s: %.3f s (best of 6)\n", names[mode], best[mode]);
  }
  if (avx512)
    std::printf("the 512-bit kernel costs %.2fx the 128-bit one's time beyond the chain (the same work)\n",
                (best[1] - best[0]) / (best[2] - best[0]));
  std::printf("(checksum %g %g)\n", b, x[0]);
  return 0;
}
