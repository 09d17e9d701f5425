#pragma once
// The tune workflow (the paper's Off-line phase, Sect 4.2, Table 2): a
// controller's gains tuned per road class, checked on held-out
// realisations against the passive car on the same roads, written as a
// controller database and its tables. `raisc tune` and a study's
// `kind: tune` stage are adapters over it and write the same files.
//
// Files (one writer, add_tune_files):
//   table     one row per road class: controller, road, optimiser, seed,
//             status, evaluations, iterations, stop reason, objective,
//             feasibility, the tuning and held-out metrics, then the gains
//   database  the controller database (one set per road class, with its
//             metrics and seeds)
//   log       the optimiser's iteration log (road, iteration, evaluations,
//             best objective and violation, mean, feasible fraction, stall)
//   gains     one row per gain: range and tuned value, with the paper's
//             Table 2 value for HOSM-NSTSM
// Wall-clock times are printed, never written: the files are a function of
// the inputs and the seed.
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config/field_registry.hpp"
#include "core/scenario/controller_database.hpp"
#include "core/io/atomic_file.hpp"
#include "optimize/tuning/tune_controller.hpp"

namespace raisc {

struct TuneWorkflowOptions {
  std::vector<std::string> roads = {"B"};  ///< ISO 8608 classes, one gain set each
  TuneOptions tune;

  /// The workflow's keys (a study's `tune:` section; raisc tune's flags):
  /// roads, optimizer, swarm, iterations, budget, stall, time_budget,
  /// realisations, held_out, objective, seed.
  void describe(FieldRegistry& r);
  std::string validate() const;
};

/// One road class tuned, as the rows it contributes to each file (a study
/// journals these, so a resumed stage writes the same files).
struct TunedRoad {
  std::string road;
  bool feasible = false;
  std::string table_row;
  std::vector<std::string> log_rows, gains_rows;
  YAML::Node set;  ///< the database set: gains, metrics, provenance
  std::string summary;  ///< one line for the terminal (includes the wall time)

  std::string payload() const;                       ///< one line
  static TunedRoad from_payload(const std::string& line);
};

/// Tunes base.controller.type on ISO road `road` (base's other settings).
TunedRoad tune_road(const ScenarioConfig& base, const std::string& road, const TuneOptions& o,
                    const IterationCallback& cb = {});

/// tune_road of each road, in order. Several roads in one process run side
/// by side, one thread each, their batches run together by one TaskBatcher
/// over o.threads (side_by_side: a swarm of 20 alone is a lane group of 16
/// and one of 4, which leaves a core waiting): the same results as one by
/// one. Under MPI (o.ranks distributed) one road at a time. cb(k, record, max) sees road k's
/// iterations and done(k, road) each road as it ends, one call at a time.
std::vector<TunedRoad> tune_roads(
    const ScenarioConfig& base, const std::vector<std::string>& roads, const TuneOptions& o,
    const std::function<void(std::size_t, const IterationRecord&, int)>& cb = {},
    const std::function<void(std::size_t, const TunedRoad&)>& done = {});

/// The problem tune_controller minimises, for a front end's own optimiser
/// (the Python package's raisc.Problem): base.controller.type's gains on
/// ISO road classes `roads` with o's realisations, objective, aggregate,
/// sprung-mass scatter, evaluator and seed. One road: that road's
/// TuningProblem. Several: one gain set for all of them, every road's
/// realisations its pieces, the objective the mean of the roads' objectives
/// and each constraint the largest of the roads' (each aggregated over its
/// own realisations as o.aggregate says). Throws ConfigError.
std::unique_ptr<Problem> roads_tuning_problem(const ScenarioConfig& base, const std::vector<std::string>& roads,
                                              const TuneOptions& o);
/// The evaluations of points xs of a problem, every piece a task of the
/// batch evaluator over `threads` threads (0: all cores) of this process.
std::vector<Evaluation> evaluate_points(const Problem& p, const std::vector<std::vector<double>>& xs, int threads);

struct TuneFiles {
  std::string table, database, log, gains;  ///< "" = not written
};

/// Stages the files of a tuned controller: `db` gives controller,
/// description and provenance; its sets are taken from `roads`.
void add_tune_files(AtomicFileSet& files, const TuneFiles& paths, ControllerDatabase db,
                    const std::vector<TunedRoad>& roads, const std::vector<GainRange>& ranges);

/// The table's header for these gains.
std::string tune_table_header(const std::vector<GainRange>& ranges);

}  // namespace raisc
