#pragma once
// The `paper-tables` stage of studies/paper.yaml: gathers the outputs of the
// paper study's stages (named by the conventions below) into the paper's
// tables and figures, our figure beside the paper's wherever it gives one:
//   table2.csv  <- tune_hosm               table4.csv <- t4_<controller>
//   table5.csv  <- t5_raisc, t5_passive    classifier.csv <- classifier_lambda_1, t4_raisc trace
//   fig6a_insensitive_index.csv, fig6b_roc.csv <- classifier_lambda_1
//   fig9a_interval.csv <- classifier_lambda_*   fig9b_features.csv <- classifier_lambda_1, classifier_cs2/3
//   fig10_psd.csv <- t4_*_psd                 fig7_8_traces.csv <- t4_raisc_trace
//   table4_robust.csv <- t4r_passive, t4r_raisc (gains of tune_hosm_robust:
//               tuned over 10 roads), t4r_raisc_paper_gains (tune_hosm's),
//               on the same fresh roads, with the violation statistics
// Every "ours" figure with replicates is a mean with a 95 % CI half-width.
#include <string>
#include <utility>
#include <vector>

#include "core/config/field_registry.hpp"

namespace raisc {

/// A paper-tables stage's `tables:` section: the replicates per road of
/// the Table 4 and Table 5 stages it reads (rows are grouped by them).
struct PaperTablesOptions {
  int t4_replicates = 1;
  int t5_replicates = 1;
  int t4r_replicates = 1;  ///< fresh roads per class of the t4r_* stages (the robust Table 4)
  void describe(FieldRegistry& r);
  std::string validate() const;
};

/// The stages (name, kind) whose outputs write_paper_tables reads; a study
/// with a paper-tables stage must have each (checked when it is loaded).
const std::vector<std::pair<std::string, std::string>>& paper_tables_inputs();

/// Writes the tables into dir; returns the files written. Throws ConfigError
/// when an expected stage output is missing.
std::vector<std::string> write_paper_tables(const std::string& dir, const PaperTablesOptions& o);

/// The names of every file write_paper_tables may write in its directory
/// (it refuses to write another): what a paper-tables stage owns.
const std::vector<std::string>& paper_table_files();

}  // namespace raisc
