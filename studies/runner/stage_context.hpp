#pragma once
// The runner's internals shared by its files (studies/runner/): the state
// of one study run, the sidecars and the cache check, what a stage reads
// from earlier stages, and each stage kind's run and plan functions, which
// stage_kinds.cpp puts in the table of kinds.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/scenario/controller_database.hpp"
#include "core/scenario/scenario_config.hpp"
#include "studies/runner/stage_journal.hpp"
#include "studies/runner/study_runner.hpp"

namespace raisc {

/// A YAML tree as JSON (the sidecars' resolved configuration): maps and
/// lists as objects and arrays, scalars as numbers, true/false or text.
nlohmann::json yaml_to_json(const YAML::Node& n);

struct StageContext {
  const StudySpec& spec;
  const StudyRunOptions& opt;
  std::string dir;
  std::map<std::string, std::string> hashes;  // stage -> content hash
  std::string study_hash;
  const Ranks& ranks;  ///< the ranks running the study (only the root writes)
  LoadReport load;     ///< the current stage's distributed work, for its sidecar
};

/// A node as YAML text (12 digits).
std::string yaml_text(const YAML::Node& n);
std::string read_file(const std::string& p);
/// A swept value as one CSV field.
std::string value_text(const YAML::Node& n);
StageOutcome outcome_of(const StudyStage& st);

/// TABLE.json: the provenance of one table (and, with `files`, the
/// stage's outputs: the stage counts as cached only when all exist).
void write_sidecar(const StageContext& cx, const StudyStage& st, const std::string& table, const std::string& hash,
                   const std::string& start, std::size_t cases, std::size_t failed, const ScenarioConfig& resolved,
                   const std::vector<std::string>& files = {});
/// FILE.json is whole and names the stage version `hash`.
bool sidecar_of(const std::string& file, const std::string& hash);
/// The stage's sidecar (written last, after every output) names this hash,
/// and every output file it lists is there with a sidecar of this hash.
bool cached(const std::string& table, const std::string& hash);

/// What a stage consumes from earlier stages, read once per stage: the
/// study base with the fitted actuator applied, and the controller database.
struct StageInputs {
  ScenarioConfig base;
  std::optional<ControllerDatabase> db;
};
StageInputs load_stage_inputs(const StageContext& cx, const StudyStage& st);
/// Collective: the stage's journal, opened by the root alone (which prints
/// its notice; `journal` stays empty on the other ranks), and the rows it
/// holds (case or road-class index -> payload) given to every rank, so that
/// every rank skips the same finished work.
std::map<std::size_t, std::string> open_stage_journal(const StageContext& cx, const StudyStage& st,
                                                      const std::string& hash, std::size_t count,
                                                      std::optional<StageJournal>& journal);
/// Collective: the root reads the earlier stages' files this stage reads
/// (database, classifier model, fitted actuator) and every other rank gets
/// them as input overlays, so that it never opens the output directory.
void share_stage_inputs(const StageContext& cx, const StudyStage& st);
/// Base of a stage before its cases: the study base, a fitted actuator, the
/// gain set for the road class (or, for RAISC, the database and classifier).
ScenarioConfig stage_base(const StageContext& cx, const StudyStage& st, const StageInputs& in,
                          const std::string& road_class_hint);
ScenarioConfig stage_base(const StageContext& cx, const StudyStage& st, const std::string& road_class_hint);
/// stage_base with the stage's set: applied.
ScenarioConfig stage_config(const StageContext& cx, const StudyStage& st);

// Each kind's run (STAGE files into cx.dir) and plan line.
StageOutcome run_simulate(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_tune(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_pareto(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_fit(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_classifier(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_classifier_robustness(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_paper_tables(StageContext& cx, const StudyStage& st, const std::string& hash);
StageOutcome run_report_stage(StageContext& cx, const StudyStage& st, const std::string& hash);
std::string plan_simulate(const StudySpec& s, const StudyStage& st, std::size_t& simulations);
std::string plan_tune(const StudySpec& s, const StudyStage& st, std::size_t& simulations);
std::string plan_pareto(const StudySpec& s, const StudyStage& st, std::size_t& simulations);

}  // namespace raisc
