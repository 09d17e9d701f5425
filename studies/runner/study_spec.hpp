#pragma once
// A YAML study (docs/studies.md): a base configuration, named profiles, and
// stages run in dependency order, each with an optional sweep.
//
//   raisc: study
//   name: passive_grid
//   seed: 7
//   include: [fitted_actuator.yaml]      # scenario fragments applied to the base first
//   base: {road: {class: B}, simulation: {duration: 10}}
//   profiles: {quick: {base: {simulation: {duration: 2}}}}
//   stages:
//     - name: grid
//       kind: simulate                  # simulate | tune | fit-actuator | train-classifier | paper-tables
//       needs: []                       # stages that must run first
//       set: {controller.type: skyhook} # stage overrides by dotted path
//       gains_from: STAGE               # a tune stage's controller database (simulate)
//       gains_file: FILE                # ... or a controller database file (relative to the study)
//       gain_set: B                     # which set (default: the road class)
//       actuator_from: STAGE            # a fit-actuator stage's actuator (any kind)
//       classifier_from: STAGE          # a train-classifier stage's model (controller raisc)
//       seed_stage: STAGE               # same case seeds as that stage (common random roads)
//       compare_to: STAGE               # eq (43) per case against that stage (same seeds), a column
//       design: nominal                 # controller designed on the stage's plant, not the case's
//       psd: true    trace: true        # extra outputs of replicate-0 cases
//       sweep:
//         grid: {vehicle.sprung_mass: [300, 342.5, 400]}
//         zip: {vehicle.damping: [800, 1200], vehicle.spring_stiffness: [15000, 21000]}
//         random: {count: 20, seed: 3, params: {vehicle.damping: {relative: 0.1}}}
//         replicates: 3                 # road realisations per case
//       summary: true                   # also a table of mean and 95 % CI over replicates
//       group_by: [vehicle.damping]     # summary groups by these swept paths ([]: one group)
//       tune: {...}  fit: {...}  classifier: {...}   # the kind's own parameters
//
// Parsing is strict: unknown keys, wrong types, sweeps over paths that do not
// exist, unknown or cyclic `needs`, consuming an output nobody produces are
// errors with file:line:column, the key path and a suggestion, before any
// work starts.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/io/content_hash.hpp"
#include "core/scenario/scenario_config.hpp"
#include "studies/workflow/classifier_workflow.hpp"
#include "studies/workflow/fit_workflow.hpp"
#include "studies/workflow/paper_tables.hpp"
#include "studies/workflow/pareto_workflow.hpp"
#include "studies/workflow/tune_workflow.hpp"

namespace raisc {

struct SweepParam {
  std::string path;
  std::string kind;            ///< grid | zip | uniform | normal | relative
  std::vector<YAML::Node> values;  ///< grid, zip
  double a = 0, b = 0;         ///< uniform [a, b], normal (mean a, sd b), relative (+- a)
};

struct StudyCase {
  std::size_t index = 0;       ///< 0-based, stable: the row's case number
  std::size_t replicate = 0;
  std::uint64_t seed = 0;      ///< derive_seed(study seed, stage name, index)
  std::vector<std::pair<std::string, YAML::Node>> assignments;  ///< swept values
};

struct StudyStage {
  std::string name, kind;
  std::vector<std::string> needs;
  std::vector<std::pair<std::string, YAML::Node>> set;
  std::string gains_from, gain_set, actuator_from;
  std::string gains_file;       ///< a controller database file instead of a tune stage's (resolved path)
  /// The controller database the stage uses: gains_file, or DIR/gains_from.yaml; "" if none.
  std::string database(const std::string& dir) const;
  std::string classifier_from;  ///< a train-classifier stage whose model a raisc controller uses
  std::string seed_stage;       ///< derive case seeds as that stage does (common random roads)
  std::string compare_to;       ///< simulate: a simulate stage on the same roads; adds eq (43)'s decrease against it
  bool design_nominal = false;  ///< controllers designed on the stage's nominal plant, not the case's
  bool psd = false;             ///< simulate: body-acceleration PSD of each replicate-0 case
  bool trace = false;           ///< simulate: trace of every replicate-0 case
  std::vector<SweepParam> grid, zip, random;
  int random_count = 0;
  std::uint64_t random_seed = 0;
  int replicates = 1;
  bool summary = false;
  /// summary: group the cases by these swept paths (the rest, random draws
  /// and replicates, pooled); unset: by every swept value (the replicates of
  /// each point); [] : all cases in one group.
  std::optional<std::vector<std::string>> group_by;
  // The kind's own options (its section: tune:, fit:, classifier:,
  // tables:; stage_kinds.hpp), read through the workflow's registry and
  // checked against its rules when the study is loaded, so that `raisc
  // check` refuses what `raisc run` would.
  TuneWorkflowOptions tune;             ///< seed derived from the stage unless given
  FitStageOptions fit;
  ClassifierTrainingConfig classifier;  ///< base and gains filled in by the runner
  RobustnessGrid robustness;            ///< classifier-robustness; seed derived from the stage unless given
  ParetoWorkflowOptions pareto;         ///< seed derived from the stage unless given
  PaperTablesOptions tables;
  YAML::Node node;     ///< the stage as written (for the content hash)
  std::vector<std::string> swept_paths() const;
};

struct StudySpec {
  std::string file;
  std::string name;
  std::uint64_t seed = 1;
  std::string profile;
  YAML::Node document;        ///< after the profile merge
  ScenarioConfig base;
  std::vector<StudyStage> stages;  ///< in dependency order

  const StudyStage* find(const std::string& name) const;
};

/// Parses and validates a study file (with a profile merged in). Throws
/// ConfigError with file:line:column.
StudySpec load_study(const std::string& file, const std::string& profile = "");

/// The cases of a stage, in index order.
std::vector<StudyCase> expand_cases(const StudySpec& s, const StudyStage& st);

/// The stage's base configuration (study base + stage set) for a case.
ScenarioConfig case_config(const StudySpec& s, const StudyStage& st, const StudyCase& c);


}  // namespace raisc
