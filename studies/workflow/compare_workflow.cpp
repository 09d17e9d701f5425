#include "studies/workflow/compare_workflow.hpp"

#include <omp.h>

#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include "core/config/config_error.hpp"
#include "core/io/csv_row.hpp"
#include "core/parallel/bytes.hpp"
#include "core/parallel/task_pool.hpp"
#include "core/stats/sample_summary.hpp"
#include "optimize/algorithm/nlopt_optimizer.hpp"
#include "optimize/tuning/tune_controller.hpp"

namespace raisc {

namespace {

/// One run's options: serial evaluation, no held-out roads.
TuneOptions run_options(const OptimizerComparisonOptions& o, const std::string& optimizer, std::uint64_t seed) {
  TuneOptions t;
  t.optimizer = optimizer;
  t.seed = seed;
  t.threads = 1;
  t.pso.swarm = o.swarm;
  t.pso.iterations = static_cast<int>(o.budget / o.swarm);
  t.budget = o.budget;
  t.held_out = 0;
  return t;
}

}  // namespace

std::vector<OptimizerRun> compare_optimizers(const ScenarioConfig& base, const OptimizerComparisonOptions& o,
                                             const Ranks& ranks) {
  if (base.controller.gain_ranges().empty())
    throw ConfigError("--controller " + base.controller.type + ": has no tuned gains");
  std::vector<std::string> names = o.optimizers;
  if (names.empty()) {
    names.push_back("pso");
    for (const auto& a : nlopt_wired_algorithms()) names.push_back("nlopt:" + a);
  }
  std::vector<OptimizerRun> runs;
  for (const auto& n : names) {
    if (auto e = run_options(o, n, 1).validate(); !e.empty()) throw ConfigError(e);
    if (n != "pso") {
      NloptOptions no;
      no.algorithm = n.substr(6);
      if (auto e = no.validate(); !e.empty()) throw ConfigError(e);
    }
    for (int s = 0; s < o.seeds; ++s) {
      OptimizerRun r;
      r.optimizer = n;
      r.seed = static_cast<std::uint64_t>(s + 1);
      runs.push_back(r);
    }
  }
  std::mutex log;
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  const std::vector<std::string> bytes = map_tasks(ranks, runs.size(), threads, [&](std::size_t i) {
    const TunedSet t = tune_controller(base, run_options(o, runs[i].optimizer, runs[i].seed));
    {
      const std::lock_guard<std::mutex> lock(log);
      std::cerr << "raisc compare-optimizers: " << runs[i].optimizer << " seed " << runs[i].seed << ": "
                << t.tuning.evaluation.objective << " in " << t.result.wall_time_s << " s\n";
    }
    ByteWriter w;
    w.put(t.tuning.evaluation.objective).put(t.tuning.evaluation.feasible()).put(t.tuning.evaluation.violation());
    w.put(static_cast<std::int64_t>(t.result.evaluations)).put(t.result.wall_time_s).put_text(t.result.stop_text());
    return w.take();
  });
  for (std::size_t i = 0; i < runs.size(); ++i) {
    ByteReader r(bytes[i]);
    runs[i].objective = r.get<double>();
    runs[i].feasible = r.get<bool>();
    runs[i].violation = r.get<double>();
    runs[i].evaluations = static_cast<long>(r.get<std::int64_t>());
    runs[i].wall_time_s = r.get<double>();
    runs[i].stop = r.get_text();
  }
  return runs;
}

std::string optimizer_runs_csv(const ScenarioConfig& base, const std::vector<OptimizerRun>& runs) {
  std::ostringstream os;
  os << std::setprecision(8);
  os << "controller,road,optimizer,tune_seed,best_objective_m_s2,feasible,violation,evaluations,wall_time_s,stop_reason\n";
  for (const auto& r : runs) {
    std::string stop = r.stop;
    for (auto& c : stop)
      if (c == ',') c = ';';
    os << base.controller.type << ',' << base.road.road_class << ',' << r.optimizer << ',' << seed_text(r.seed) << ','
       << r.objective << ',' << (r.feasible ? "true" : "false") << ',' << r.violation << ',' << r.evaluations << ','
       << r.wall_time_s << ',' << stop << '\n';
  }
  return os.str();
}

std::string optimizer_summary_csv(const ScenarioConfig& base, const std::vector<OptimizerRun>& runs, long budget) {
  std::ostringstream os;
  os << std::setprecision(8);
  os << "controller,road,optimizer,runs,best_objective_m_s2_mean,best_objective_m_s2_sd,best_objective_m_s2_min,"
        "best_objective_m_s2_max,feasible_runs,evaluations_mean,wall_time_s_mean,budget\n";
  std::vector<std::string> names;
  for (const auto& r : runs)
    if (names.empty() || names.back() != r.optimizer) names.push_back(r.optimizer);
  for (const auto& n : names) {
    std::vector<double> best, evals, wall;
    int feasible = 0;
    for (const auto& r : runs) {
      if (r.optimizer != n) continue;
      best.push_back(r.objective);
      evals.push_back(static_cast<double>(r.evaluations));
      wall.push_back(r.wall_time_s);
      feasible += r.feasible;
    }
    const auto b = summarize(best);
    os << base.controller.type << ',' << base.road.road_class << ',' << n << ',' << b.n << ',' << b.mean << ','
       << csv_number(b.stddev, 6) << ',' << csv_number(b.min, 6) << ',' << csv_number(b.max, 6) << ',' << feasible << ','
       << summarize(evals).mean << ',' << summarize(wall).mean << ',' << budget << '\n';
  }
  return os.str();
}

}  // namespace raisc
