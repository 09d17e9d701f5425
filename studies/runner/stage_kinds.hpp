#pragma once
// The stage kinds of a study by name (docs/studies.md): what a kind's
// options section is called, its keys (the workflow's own registry, the
// same as the subcommand's flags), what its outputs are to the stages that
// consume them, how `raisc check` describes it and how `raisc run` runs it.
// One table, in stage_kinds.cpp; the loader (study_spec.cpp), the runner,
// the plan printer and `raisc keys --stage` read it. A new kind is an entry
// there, its run function (workflow_stages.cpp) and a workflow under
// studies/workflow/ (docs/architecture.md).
#include <functional>
#include <string>
#include <vector>

#include "core/config/field_registry.hpp"

namespace raisc {

struct StudySpec;
struct StudyStage;
struct StageContext;  ///< the runner's state (study_runner.cpp)
struct StageOutcome;

struct StageKind {
  std::string name;      ///< simulate | tune | fit-actuator | train-classifier | paper-tables
  std::string section;   ///< the options section's key in a stage ("" = none)
  std::string doc;       ///< one line
  std::string produces;  ///< what a consumer reads from it ("" = nothing consumable)
  /// Binds the section's keys to the stage's options.
  std::function<void(StudyStage&, FieldRegistry&)> describe;
  /// The options' rules ("" when they hold).
  std::function<std::string(const StudyStage&)> validate;
  /// The plan line after "stage NAME [kind]"; adds its closed-loop runs to `simulations`.
  std::function<std::string(const StudySpec&, const StudyStage&, std::size_t& simulations)> plan;
  std::function<StageOutcome(StageContext&, const StudyStage&, const std::string& hash)> run;
  /// The files the stage may write in the output directory (names, each
  /// with its sidecar NAME.json): the loader refuses two stages on one file.
  std::function<std::vector<std::string>(const StudyStage&)> outputs;
};

const std::vector<StageKind>& stage_kinds();
/// nullptr when no kind has that name.
const StageKind* find_stage_kind(const std::string& name);

}  // namespace raisc
