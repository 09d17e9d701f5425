#include "studies/runner/stage_kinds.hpp"

#include "studies/runner/stage_context.hpp"
#include "studies/workflow/classifier_workflow.hpp"
#include "studies/workflow/paper_tables.hpp"

namespace raisc {

namespace {

using Outputs = std::function<std::vector<std::string>(const StudyStage&)>;

/// The files of a kind that writes STAGE + each suffix.
Outputs named(std::initializer_list<const char*> suffixes) {
  return [v = std::vector<std::string>(suffixes.begin(), suffixes.end())](const StudyStage& st) {
    std::vector<std::string> out;
    for (const auto& x : v) out.push_back(st.name + x);
    return out;
  };
}

std::vector<StageKind> build_stage_kinds() {
  // Each kind's files are those its writer (simulate_stage.cpp,
  // workflow_stages.cpp) writes; tests/study_engine_test.cpp checks a run's
  // files against them.
  std::vector<StageKind> v;
  v.push_back({"simulate", "", "closed-loop runs, one per case of the sweep", "",
               [](StudyStage&, FieldRegistry&) {}, [](const StudyStage&) { return std::string(); }, plan_simulate,
               run_simulate, [](const StudyStage& st) {
                 std::vector<std::string> out = {st.name + ".csv"};
                 if (st.summary) out.push_back(st.name + "_summary.csv");
                 if (st.psd) out.push_back(st.name + "_psd.csv");
                 if (st.trace) out.push_back(st.name + "_trace.csv");
                 return out;
               }});
  v.push_back({"tune", "tune", "a controller's gains per road class (studies/workflow/tune_workflow.hpp)",
               "controller database", [](StudyStage& st, FieldRegistry& r) { st.tune.describe(r); },
               [](const StudyStage& st) { return st.tune.validate(); }, plan_tune, run_tune, named({".csv", ".yaml", "_log.csv", "_gains.csv"})});
  v.push_back({"pareto", "pareto",
               "Pareto fronts of a design's gains per road class by NSGA-II, or the H2 reference front "
               "(studies/workflow/pareto_workflow.hpp)",
               "", [](StudyStage& st, FieldRegistry& r) { st.pareto.describe(r); },
               [](const StudyStage& st) { return st.pareto.validate(); }, plan_pareto, run_pareto, named({".csv", "_summary.csv", "_log.csv"})});
  v.push_back({"fit-actuator", "fit", "the actuator fitted to a synthetic bench test (studies/workflow/fit_workflow.hpp)",
               "fitted actuator", [](StudyStage& st, FieldRegistry& r) { st.fit.describe(r); },
               [](const StudyStage& st) { return st.fit.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) { return std::string(": 1 fit"); }, run_fit,
               named({".csv", "_actuator.yaml", "_outliers.csv", "_bench.csv", "_design.yaml"})});
  v.push_back({"train-classifier", "classifier", "the road classifier (studies/workflow/classifier_workflow.hpp)",
               "classifier", [](StudyStage& st, FieldRegistry& r) { describe_classifier_training(st.classifier, r); },
               [](const StudyStage& st) { return st.classifier.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) {
                 return std::string(": insensitive index, training, testing and validation runs");
               },
               run_classifier, named({".yaml", ".csv", "_fig6a.csv", "_roc.csv", "_confusion.csv", "_validation.csv"})});
  v.push_back({"classifier-robustness", "robustness",
               "frames right per design x speed x road class, the pnn model beside iso_psd "
               "(studies/workflow/classifier_workflow.hpp)",
               "", [](StudyStage& st, FieldRegistry& r) { describe_classifier_robustness(st.robustness, r); },
               [](const StudyStage& st) { return st.robustness.validate(); },
               [](const StudySpec&, const StudyStage& st, std::size_t& sims) {
                 sims += st.robustness.cells();
                 return ": " + std::to_string(st.robustness.cells()) + " cells, each scored by pnn and iso_psd";
               },
               run_classifier_robustness, named({".csv"})});
  v.push_back({"paper-tables", "tables", "the paper's tables from the paper study's stages (studies/workflow/paper_tables.hpp)",
               "", [](StudyStage& st, FieldRegistry& r) { st.tables.describe(r); },
               [](const StudyStage& st) { return st.tables.validate(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) { return std::string(": tables and figures"); },
               run_paper_tables, [](const StudyStage& st) {
                 std::vector<std::string> out = paper_table_files();
                 out.push_back(st.name + ".csv");  // the stage's marker
                 return out;
               }});
  v.push_back({"report", "", "one self-contained HTML report of the study's directory (docs/report.md); without needs: "
               "after every other stage", "", [](StudyStage&, FieldRegistry&) {}, [](const StudyStage&) { return std::string(); },
               [](const StudySpec&, const StudyStage&, std::size_t&) { return std::string(": one HTML file, report.html"); },
               run_report_stage,
               [](const StudyStage& st) { return std::vector<std::string>{st.name + ".csv", "report.html"}; }});
  return v;
}

}  // namespace

const std::vector<StageKind>& stage_kinds() {
  static const std::vector<StageKind> v = build_stage_kinds();
  return v;
}

const StageKind* find_stage_kind(const std::string& name) {
  for (const auto& k : stage_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace raisc
