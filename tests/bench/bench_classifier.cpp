// Benchmark: classifying one frame, both methods in one run: the PNN of a
// trained model (features of its bands + the PNN over its patterns) and the
// model-based iso_psd (multitaper periodogram of the reconstructed road and
// the ISO fit). Usage: bench_classifier MODEL.yaml
#include <chrono>
#include <cstdio>

#include "core/classify/road_classifier.hpp"
#include "core/random/rng.hpp"

using namespace raisc;

namespace {

/// Seconds per frame of classify_frames over 50 frames of noise, best of 3.
double per_frame(const ClassifierModel& m, const ClassifierInput& in, long& outputs) {
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto frames = classify_frames(m, in);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    outputs = 0;
    for (const auto& f : frames) outputs += f.status != FrameStatus::none;
    best = std::min(best, s / static_cast<double>(outputs));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_classifier MODEL.yaml (e.g. results/components/classifier.yaml)\n");
    return 2;
  }
  const ClassifierModel pnn = load_classifier(argv[1]);
  const VehicleParams car;  // the paper's
  const ClassifierModel iso = iso_psd_model(car.sprung_mass, car.unsprung_mass, car.tire_stiffness, pnn);
  Rng rng(1);
  ClassifierInput in;
  in.speed = 40 / 3.6;
  in.filter_rate = 10000;
  for (std::size_t i = 0; i < static_cast<std::size_t>(pnn.frame_samples()) * 50; ++i) {
    in.wheel_acc.push_back(3.0 * rng.normal());
    in.body_acc.push_back(0.5 * rng.normal());
  }
  long n_pnn = 0, n_iso = 0;
  const double t_pnn = per_frame(pnn, in, n_pnn), t_iso = per_frame(iso, in, n_iso);
  std::printf("pnn:     %ld frames (features + PNN over %zu patterns): %.1f us per frame\n", n_pnn,
              pnn.pnn.patterns.size(), 1e6 * t_pnn);
  std::printf("iso_psd: %ld frames (%d tapers, reconstruction + ISO fit): %.1f us per frame (%.2fx the pnn's)\n", n_iso,
              iso.iso.tapers, 1e6 * t_iso, t_iso / t_pnn);
  return 0;
}
