// raisc compare-optimizers: PSO against NLopt algorithms on one tuning
// problem, several seeds each, the same evaluation budget.
#include <omp.h>

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/csv_row.hpp"
#include "core/road/iso8608.hpp"
#include "core/stats/sample_summary.hpp"
#include "optimize/tuning/tune_controller.hpp"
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
    if (base.controller.gain_ranges().empty())
      throw ConfigError("--controller " + base.controller.type + ": has no tuned gains");
    std::vector<std::string> names = split(opt->optimizers);
    if (names.empty()) {
      names.push_back("pso");
      for (const auto& a : nlopt_wired_algorithms()) names.push_back("nlopt:" + a);
    }
    struct Job {
      std::string optimizer;
      std::uint64_t seed;
      TunedSet result;
    };
    std::vector<Job> jobs;
    for (const auto& n : names)
      for (int s = 0; s < opt->seeds; ++s) {
        TuneOptions t;
        t.optimizer = n;
        if (auto e = t.validate(); !e.empty()) throw ConfigError(e);
        if (n != "pso") {
          NloptOptions no;
          no.algorithm = n.substr(6);
          if (auto e = no.validate(); !e.empty()) throw ConfigError(e);
        }
        jobs.push_back({n, static_cast<std::uint64_t>(s + 1), {}});
      }
    // Jobs in parallel, each evaluating serially: the budget is counted
    // per run and the results do not depend on the thread count.
    const int threads = opt->threads > 0 ? opt->threads : omp_get_max_threads();
    std::vector<std::exception_ptr> errors(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      try {
        TuneOptions t;
        t.optimizer = jobs[i].optimizer;
        t.seed = jobs[i].seed;
        t.threads = 1;
        t.pso.swarm = opt->swarm;
        t.pso.iterations = static_cast<int>(opt->budget / opt->swarm);
        t.budget = opt->budget;
        t.held_out = 0;
        jobs[i].result = tune_controller(base, t);
#pragma omp critical
        std::cerr << "raisc compare-optimizers: " << jobs[i].optimizer << " seed " << jobs[i].seed << ": "
                  << jobs[i].result.tuning.evaluation.objective << " in " << jobs[i].result.result.wall_time_s << " s\n";
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
    std::ostringstream runs, summary;
    runs << std::setprecision(8);
    summary << std::setprecision(8);
    runs << "controller,road,optimizer,tune_seed,best_objective_m_s2,feasible,violation,evaluations,wall_time_s,stop_reason\n";
    summary << "controller,road,optimizer,runs,best_objective_m_s2_mean,best_objective_m_s2_sd,best_objective_m_s2_min,"
               "best_objective_m_s2_max,feasible_runs,evaluations_mean,wall_time_s_mean,budget\n";
    for (const auto& n : names) {
      std::vector<double> best, evals, wall;
      int feasible = 0;
      for (const auto& j : jobs) {
        if (j.optimizer != n) continue;
        const auto& r = j.result;
        std::string stop = r.result.stop_text();
        for (auto& c : stop)
          if (c == ',') c = ';';
        runs << base.controller.type << ',' << base.road.road_class << ',' << n << ',' << seed_text(j.seed) << ','
             << r.tuning.evaluation.objective << ',' << (r.tuning.evaluation.feasible() ? "true" : "false") << ','
             << r.tuning.evaluation.violation() << ',' << r.result.evaluations << ',' << r.result.wall_time_s << ','
             << stop << '\n';
        best.push_back(r.tuning.evaluation.objective);
        evals.push_back(static_cast<double>(r.result.evaluations));
        wall.push_back(r.result.wall_time_s);
        feasible += r.tuning.evaluation.feasible();
      }
      const auto b = summarize(best);
      summary << base.controller.type << ',' << base.road.road_class << ',' << n << ',' << b.n << ',' << b.mean << ','
              << csv_number(b.stddev, 6) << ',' << csv_number(b.min, 6) << ',' << csv_number(b.max, 6) << ',' << feasible << ',' << summarize(evals).mean << ','
              << summarize(wall).mean << ',' << opt->budget << '\n';
    }
    std::string sum_path = opt->out;
    const auto dot = sum_path.rfind(".csv");
    sum_path = (dot == std::string::npos ? sum_path : sum_path.substr(0, dot)) + "_summary.csv";
    AtomicFileSet files;  // the runs and their summary, or neither
    files.add(opt->out, runs.str());
    files.add(sum_path, summary.str());
    commit_with_provenance(files, opt->threads);
    std::cerr << summary.str();
    (void)exit_code;
  });
}

}  // namespace raisc::cli
