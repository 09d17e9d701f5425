#pragma once
// The pareto workflow (docs/tuning.md "Pareto fronts"): a design's front of
// two or more objectives per road class by NSGA-II, beside the passive car's
// point on the same roads, with its hypervolume; or, with model h2, the
// reference front of LQR / H2 full-state feedback with an ideal force
// actuator in closed form. `raisc pareto` and a study's `kind: pareto`
// stage are adapters over it and write the same files.
//
// Files (one writer, add_pareto_files):
//   front    one row per non-dominated point: controller, road, point, the
//            objectives, the kept constraints' g (<= 0), the gains
//   summary  one row per road class: controller, road, model, seed, budget,
//            status, points, the passive point, the hypervolume's reference
//            point (reference_scale x the passive point) and hypervolume,
//            and the best first objective among the points no worse than the
//            passive car in every other objective, with its decrease
//   log      road, generation, evaluations, points of the archive's front
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"
#include "core/io/atomic_file.hpp"
#include "core/parallel/ranks.hpp"
#include "core/parallel/task_batcher.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/scenario/scenario_config.hpp"
#include "optimize/algorithm/nsga2.hpp"

namespace raisc {

struct ParetoWorkflowOptions {
  std::vector<std::string> roads = {"C"};  ///< ISO 8608 classes, one front each
  std::vector<std::string> objectives = {"rms_body_acc", "max_tire_load_ratio"};
  std::string model = "simulation";        ///< simulation | h2 (the reference front)
  Nsga2Options nsga2;
  int realisations = 1;                    ///< road realisations per evaluation
  std::string aggregate = "worst";         ///< peak objectives and constraints over the realisations
  double sprung_mass_scatter = 0.0;        ///< TuningScenario::sprung_mass_scatter (designs and passive alike)
  std::string evaluator = "lanes";         ///< lanes | scalar (TuningScenario::lanes)
  double reference_scale = 2.0;            ///< hypervolume reference point = this x the passive point
  double preview = 0.0;                    ///< road preview horizon [s] (preview.horizon_s of the runs; 0: none)
  std::uint64_t seed = 1;
  // Not keys: where the evaluations run (`batcher`: with other fronts',
  // pareto_roads).
  int threads = 0;
  const Ranks* ranks = nullptr;
  LoadReport* load = nullptr;
  TaskBatcher* batcher = nullptr;

  /// The workflow's keys (a study's `pareto:` section; raisc pareto's flags).
  void describe(FieldRegistry& r);
  std::string validate() const;
  /// Closed-loop runs of one road class (0 for model h2).
  double runs_per_road() const;
};

/// One road class's front, as the rows it contributes to each file (a
/// study journals these, so a resumed stage writes the same files).
struct FrontRoad {
  std::string road;
  bool found = false;  ///< at least one feasible point
  std::string header;  ///< the front file's header (the same for every road of a run)
  std::vector<std::string> front_rows, log_rows;
  std::string summary_row;
  std::string summary;  ///< one line for the terminal (includes the wall time)

  std::string payload() const;  ///< one line
  static FrontRoad from_payload(const std::string& line);
};

/// The front of base.controller.type (or, model h2, the reference) on ISO
/// road `road` with base's other settings. Throws ConfigError for bad
/// options or configuration.
FrontRoad pareto_road(const ScenarioConfig& base, const std::string& road, const ParetoWorkflowOptions& o,
                      const GenerationCallback& cb = {});

/// pareto_road of each road, in order; several roads in one process side by
/// side, their batches run together (side_by_side, as tune_roads): the same
/// fronts as one by one. done(k, front) as each ends, one call at a time.
std::vector<FrontRoad> pareto_roads(const ScenarioConfig& base, const std::vector<std::string>& roads,
                                    const ParetoWorkflowOptions& o,
                                    const std::function<void(std::size_t, const FrontRoad&)>& done = {});

struct ParetoFiles {
  std::string front, summary, log;  ///< "" = not written
};

/// The summary file's header for these objectives.
std::string pareto_summary_header(const std::vector<std::string>& objectives);

/// Stages the files of a run over `roads` (all of one design and options).
void add_pareto_files(AtomicFileSet& files, const ParetoFiles& paths, const ParetoWorkflowOptions& o,
                      const std::vector<FrontRoad>& roads);

}  // namespace raisc
