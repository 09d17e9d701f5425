#include "optimize/classifier/classifier_robustness.hpp"

#include <omp.h>

#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/work_limits.hpp"
#include "core/parallel/bytes.hpp"
#include "core/random/rng.hpp"
#include "core/road/iso8608.hpp"
#include "core/scenario/run_scenario.hpp"
#include "optimize/classifier/classifier_training.hpp"

namespace raisc {

std::string RobustnessGrid::validate() const {
  if (controllers.empty() || speeds.empty() || classes.empty())
    return "--controllers, --speeds, --classes (controllers, speeds, classes): each needs at least one value";
  if (auto e = designs_rule(controllers); !e.empty()) return e;
  if (auto e = speeds_rule(speeds); !e.empty()) return e;
  for (const auto& c : classes)
    if (!is_iso8608_class(c)) return RoadClass::rule("--classes (classes): " + shown_value(c));
  if (!(std::isfinite(duration) && duration > 0)) return "--duration (duration): must be a finite number > 0 s";
  if (auto e = work_limit_message("--duration x cells (duration x controllers x speeds x classes)",
                                  duration * static_cast<double>(cells()), kMaxClassifierSeconds, 0, 1e-4);
      !e.empty())
    return e;
  return threads_rule(threads);
}

std::vector<RobustnessCell> evaluate_robustness(const ScenarioConfig& base, const ControllerDatabase& db,
                                                const std::vector<const ClassifierModel*>& models,
                                                const RobustnessGrid& g) {
  if (auto e = g.validate(); !e.empty()) throw ConfigError(e);
  if (models.empty()) throw ConfigError("classifier robustness: no model to evaluate");
  const ClassifierModel& first = *models.front();
  for (const ClassifierModel* m : models)
    if (m->rate != first.rate || m->frame != first.frame || m->overlap != first.overlap || m->cutoff != first.cutoff ||
        m->filter_order != first.filter_order)
      throw ConfigError("classifier robustness: the models must share rate, cut-off, filter order, frame and overlap");
  // Each design's scenario is built (and checked) before any run.
  std::vector<ScenarioConfig> designs;
  for (const auto& c : g.controllers) designs.push_back(with_design(base, db, c));
  const std::size_t V = g.speeds.size(), R = g.classes.size(), N = g.cells();
  std::size_t done = 0;
  auto tick = [&] {
#pragma omp critical(raisc_robustness_progress)
    {
      ++done;
      if (g.progress) g.progress(done, N);
    }
  };
  // Per cell: the run's status, then per model the counts.
  auto cell_cfg = [&](std::size_t i) {
    const std::size_t d = i / (V * R), v = (i / R) % V, r = i % R;
    ScenarioConfig s = designs[d];
    s.road.type = "iso";
    s.road.road_class = g.classes[r];
    s.road.speed_kmh = g.speeds[v];
    s.simulation.duration = g.duration;
    s.simulation.seed = derive_seed(g.seed, "robustness", i);
    return s;
  };
  // The cells' runs in lane groups (their signals captured together).
  const auto results = map_task_groups(
      g.ranks ? *g.ranks : Ranks::self(), N, classifier_lane_group(cell_cfg(0).simulation.steps()),
      g.threads > 0 ? g.threads : omp_get_max_threads(), [&](std::size_t begin, std::size_t count) {
        std::vector<ScenarioConfig> cfgs;
        for (std::size_t i = begin; i < begin + count; ++i) cfgs.push_back(cell_cfg(i));
        const std::vector<CapturedSignal> sigs = capture_signals(cfgs, first);
        std::vector<std::string> bytes;
        for (std::size_t i = begin; i < begin + count; ++i) {
          const CapturedSignal& sig = sigs[i - begin];
          const std::size_t r = i % R;
          ByteWriter w;
          if (!sig.failure.empty()) {
            w.put_text(sig.failure);
            tick();
            bytes.push_back(w.take());
            continue;
          }
          w.put_text("ok");
          w.put<std::int32_t>(sig.constraints_ok ? 1 : 0).put<double>(sig.max_tire_load_ratio);
          for (const ClassifierModel* m : models) {
            int frames = 0, right = 0, wrong = 0, unknown = 0;
            for (const auto& o : classify_frames(*m, sig.in)) {
              if (o.status == FrameStatus::none) continue;
              ++frames;
              if (o.status == FrameStatus::unknown) ++unknown;
              else if (m->class_names[static_cast<std::size_t>(o.cls)] == g.classes[r]) ++right;
              else ++wrong;
            }
            w.put<std::int32_t>(frames).put<std::int32_t>(right).put<std::int32_t>(wrong).put<std::int32_t>(unknown);
          }
          tick();
          bytes.push_back(w.take());
        }
        return bytes;
      }, g.load);
  // Rows model-major; each cell's bytes read once.
  std::vector<RobustnessCell> out(models.size() * N);
  for (std::size_t i = 0; i < N; ++i) {
    RobustnessCell cell;
    cell.controller = g.controllers[i / (V * R)];
    cell.speed_kmh = g.speeds[(i / R) % V];
    cell.road = g.classes[i % R];
    cell.road_seed = road_seed_of(derive_seed(g.seed, "robustness", i));
    ByteReader b(results[i]);
    cell.status = b.get_text();
    if (cell.status == "ok") {
      cell.constraints_ok = b.get<std::int32_t>() != 0;
      cell.max_tire_load_ratio = b.get<double>();
    }
    for (std::size_t mi = 0; mi < models.size(); ++mi) {
      RobustnessCell& c = out[mi * N + i];
      c = cell;
      c.method = models[mi]->method;
      if (cell.status != "ok") continue;
      c.frames = b.get<std::int32_t>();
      c.right = b.get<std::int32_t>();
      c.wrong = b.get<std::int32_t>();
      c.unknown = b.get<std::int32_t>();
    }
  }
  return out;
}

}  // namespace raisc
