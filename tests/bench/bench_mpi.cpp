// MPI costs on this machine, the inputs of scripts/scaling/predict_scaling.py
// (docs/scaling.md). Run on 2 ranks:
//   mpirun -n 2 build/bench_mpi [ROUNDS]
// Prints, from rank 0:
//   pingpong_us      half the round trip of a 64-byte message (Ranks::send/receive)
//   task_round_us    what one task on another rank costs the pool beyond its
//                    own work (request with the last result, the root's
//                    dispatch, the reply): tasks of 2 ms each, rank 1's
//                    time per task minus 2 ms
//   broadcast_us     broadcast of 64 KiB (a generation's results) to every rank
//   barrier_us       one barrier
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"

using namespace raisc;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  ParallelSession session(argc, argv);
  const Ranks& w = Ranks::world();
  if (w.size() < 2) {
    std::fprintf(stderr, "bench_mpi: run on 2 ranks: mpirun -n 2 %s [ROUNDS]\n", argv[0]);
    return 2;
  }
  begin_collective_work();
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 2000;
  auto us = [](Clock::time_point t0, int n) {
    return 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
  };
  const std::string msg(64, 'x');
  w.barrier();
  auto t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    if (w.rank() == 0) {
      w.send(1, 7, msg);
      w.receive(1, 8);
    } else if (w.rank() == 1) {
      w.receive(0, 7);
      w.send(0, 8, msg);
    }
  }
  const double pingpong = us(t0, rounds) / 2.0;
  w.barrier();
  // Tasks of 200 us (spun, not slept: a sleep's granularity would swamp it).
  constexpr double kTaskUs = 2000.0;
  auto spin = [](std::size_t) {
    const auto t = Clock::now();
    while (std::chrono::duration<double, std::micro>(Clock::now() - t).count() < kTaskUs) {
    }
    return std::string(8, 'r');
  };
  t0 = Clock::now();
  const LoadReport load = run_tasks(w, static_cast<std::size_t>(rounds), 1, spin, [](std::size_t, const std::string&) {});
  const double pool_wall = us(t0, 1);
  w.barrier();
  std::string big(65536, 'b');
  t0 = Clock::now();
  for (int i = 0; i < rounds / 10; ++i) w.broadcast(big);
  const double bcast = us(t0, rounds / 10);
  t0 = Clock::now();
  for (int i = 0; i < rounds / 10; ++i) w.barrier();
  const double barrier = us(t0, rounds / 10);
  if (w.root()) {
    const std::size_t remote = load.ranks.size() > 1 ? load.ranks[1].tasks : 0;
    std::printf("ranks %d, rounds %d\n", w.size(), rounds);
    std::printf("pingpong_us %.2f\n", pingpong);
    std::printf("task_round_us %.2f  (%zu of %d tasks of %.0f us ran on rank 1, in %.0f us of pool wall time)\n",
                remote > 0 ? pool_wall / static_cast<double>(remote) - kTaskUs : 0.0, remote, rounds, kTaskUs, pool_wall);
    std::printf("broadcast_64KiB_us %.2f\n", bcast);
    std::printf("barrier_us %.2f\n", barrier);
  }
  return 0;
}
