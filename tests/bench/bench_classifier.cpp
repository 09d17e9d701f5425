// Benchmark: classifying one frame (features of the model's bands + PNN) and
// training a classifier. Usage: bench_classifier MODEL.yaml
#include <chrono>
#include <cstdio>

#include "core/classify/road_classifier.hpp"
#include "core/random/rng.hpp"

using namespace raisc;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_classifier MODEL.yaml (e.g. results/components/classifier.yaml)\n");
    return 2;
  }
  const ClassifierModel m = load_classifier(argv[1]);
  Rng rng(1);
  std::vector<double> x(static_cast<std::size_t>(m.frame_samples()) * 50);
  for (auto& v : x) v = 3.0 * rng.normal();
  const auto t0 = std::chrono::steady_clock::now();
  const auto frames = classify_frames(m, x);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  long outputs = 0;
  for (const auto& f : frames) outputs += f.has_output;
  std::printf("%ld frames (features + PNN over %zu patterns) in %.4f s = %.1f us per frame\n", outputs,
              m.pnn.patterns.size(), s, 1e6 * s / static_cast<double>(outputs));
  return 0;
}
