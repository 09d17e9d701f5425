// raisc compare-optimizers: PSO against NLopt algorithms on one tuning
// problem, several seeds each, the same evaluation budget.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/csv_row.hpp"
#include "core/road/iso8608.hpp"
#include "core/stats/sample_summary.hpp"
#include "core/parallel/ranks.hpp"
#include "studies/workflow/compare_workflow.hpp"
#include "core/config/work_limits.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/provenance.hpp"
#include "studies/cli/scenario_options.hpp"

namespace raisc::cli {

namespace {
struct CompareOptions {
  ScenarioOptions scenario;
  std::string optimizers;
  int seeds = 3;
  long budget = 2000;
  int swarm = 20;
  int threads = 0;
  std::string out = "optimizers.csv";
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');)
    if (!x.empty()) out.push_back(x);
  return out;
}
}  // namespace

void add_compare_optimizers(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<CompareOptions>();
  opt->scenario.duration = 10.0;
  opt->scenario.road = "B";
  CLI::App* cmd = app.add_subcommand(
      "compare-optimizers",
      "Run PSO and NLopt algorithms on the same tuning problem (controller, road class, scenario)\n"
      "with the same evaluation budget and several tuning seeds each. Writes one row per run to\n"
      "--out and the per-optimizer summary (best objective mean and spread, feasible runs,\n"
      "evaluations, wall time) to the same name with _summary.");
  opt->scenario.add_to(*cmd, ScenarioOptions::kAll & ~ScenarioOptions::kGains);  // the gains are what it tunes
  cmd->add_option("--optimizers", opt->optimizers,
                  "comma-separated list (default pso and every wired NLopt algorithm: nlopt:GN_ISRES, ...)");
  cmd->add_option("--seeds", opt->seeds, "tuning seeds per optimizer (default 3)")->check(CLI::Range(1, 1000));
  cmd->add_option("--budget", opt->budget, "evaluations per run (default 2000 = 20 x 100)")->check(CLI::Range(2L, static_cast<long>(kMaxTuneRuns)));
  cmd->add_option("--swarm", opt->swarm, "PSO swarm size (iterations = budget / swarm)")->check(CLI::Range(2, kMaxSwarm));
  cmd->add_option("--threads", opt->threads, "runs in parallel (default all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--out", opt->out, "per-run CSV (default optimizers.csv)");
  cmd->callback([opt, &exit_code] {
    ConfigSources src;
    const ScenarioConfig base = opt->scenario.resolve(src);
    OptimizerComparisonOptions o;
    o.optimizers = split(opt->optimizers);
    o.seeds = opt->seeds;
    o.budget = opt->budget;
    o.swarm = opt->swarm;
    o.threads = opt->threads;
    const std::vector<OptimizerRun> runs = compare_optimizers(base, o, Ranks::self());
    const std::string summary = optimizer_summary_csv(base, runs, opt->budget);
    std::string sum_path = opt->out;
    const auto dot = sum_path.rfind(".csv");
    sum_path = (dot == std::string::npos ? sum_path : sum_path.substr(0, dot)) + "_summary.csv";
    AtomicFileSet files;  // the runs and their summary, or neither
    files.add(opt->out, optimizer_runs_csv(base, runs));
    files.add(sum_path, summary);
    commit_with_provenance(files, opt->threads);
    std::cerr << summary;
    (void)exit_code;
  });
}

}  // namespace raisc::cli
