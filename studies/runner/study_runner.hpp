#pragma once
// Runs a StudySpec: stages in dependency order, each skipped when its
// content hash (stage as written, resolved base, profile, the hashes of the
// stages it needs, a gains_file's content, raisc version and the binary's
// identity, FNV-1a of its bytes) matches the one recorded beside its table.
// Simulate stages run their cases in parallel (OpenMP threads, and MPI
// ranks when given; core/parallel/task_pool.hpp); each finished
// case is appended to DIR/.journal/STAGE.csv and flushed, so `resume`
// skips finished cases after Ctrl-C, kill -9 or a crash; final tables are
// written atomically and are byte-identical whatever the thread count and
// across resume. A failed case (diverged, invalid parameters) is a row with
// its status and message; the study goes on.
//
// Outputs in DIR (default results/STUDY_NAME):
//   STAGE.csv        simulate: one row per case with metric columns (wide);
//                    tune: one row per road class with the gains and metrics;
//                    fit-actuator: the fit report
//   STAGE_summary.csv  simulate with summary: mean and 95 % CI over replicates
//   STAGE.yaml       tune: the controller database
//   STAGE_actuator.yaml  fit-actuator: the fitted actuator section (usable fits)
//   STAGE_outliers.csv, STAGE_bench.csv, STAGE_design.yaml  fit-actuator: the
//                    outlier report, the record, the design (design: true)
//   *.json           sidecar provenance of every table
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/parallel/ranks.hpp"
#include "core/parallel/task_pool.hpp"
#include "studies/runner/study_spec.hpp"

namespace raisc {

struct StudyRunOptions {
  std::string out_dir;  ///< default results/NAME
  int threads = 0;
  bool resume = false;
  bool force = false;               ///< recompute every stage run, cached or not
  std::set<std::string> only;       ///< run these stages only (stages_with_needs); empty: all
  /// The MPI ranks running this study together (SPMD: every rank calls
  /// run_study with the same spec and options; docs/scaling.md); nullptr:
  /// this process alone. Only the root touches the output directory.
  const Ranks* ranks = nullptr;
  /// Called after every case: stage name, cases done, cases total.
  std::function<void(const std::string&, std::size_t, std::size_t)> progress;
};

struct StageOutcome {
  std::string name, kind;
  bool cached = false;
  bool skipped = false;  ///< not asked for (--only)
  std::size_t cases = 0, failed = 0, resumed = 0;
  std::vector<std::string> files;
  LoadReport load;  ///< where the stage's distributed work went (complete on the root)
  double wall_s = 0.0;  ///< the stage's wall time on this rank (0 when cached or skipped)
};

struct StudyOutcome {
  std::vector<StageOutcome> stages;
  bool any_failed = false;
};

StudyOutcome run_study(const StudySpec& s, const StudyRunOptions& o);

/// `names` and every stage they need, directly or not (raisc run --only).
/// Throws ConfigError naming a stage the study does not have.
std::set<std::string> stages_with_needs(const StudySpec& s, const std::vector<std::string>& names);

/// The plan `raisc check` prints: stages, cases, simulations.
std::string describe_study_plan(const StudySpec& s);

/// Header and metric columns of a simulate stage's table (the columns of
/// the stage's vehicle.layout).
std::string simulate_table_header(const StudyStage& st, VehicleLayout layout = VehicleLayout::quarter);

}  // namespace raisc
