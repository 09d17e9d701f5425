#include "optimize/algorithm/nsga2.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/config/config_error.hpp"
#include "core/config/work_limits.hpp"
#include "core/random/rng.hpp"
#include "optimize/algorithm/pagmo_calls.hpp"
#include "optimize/algorithm/pareto_front.hpp"

namespace raisc {

std::string Nsga2Options::validate() const {
  if (population < 8 || population % 4 != 0)
    return "nsga2.population = " + std::to_string(population) + ": must be a multiple of 4 and >= 8";
  if (auto e = work_limit_message("nsga2.population", population, kMaxSwarm); !e.empty()) return e;
  if (generations < 0) return "nsga2.generations = " + std::to_string(generations) + ": must be >= 0";
  if (auto e = work_limit_message("nsga2.generations", generations, kMaxIterations); !e.empty()) return e;
  if (!(crossover >= 0 && crossover < 1)) return "nsga2.crossover: must lie in [0, 1)";
  if (!(eta_crossover >= 1 && eta_crossover < 100)) return "nsga2.eta_crossover: must lie in [1, 100)";
  if (!(mutation >= 0 && mutation <= 1)) return "nsga2.mutation: must lie in [0, 1] (0: 1 / dimension)";
  if (!(eta_mutation >= 1 && eta_mutation <= 100)) return "nsga2.eta_mutation: must lie in [1, 100]";
  return {};
}

std::vector<double> nsga2_fitness(const Evaluation& e, std::size_t objectives) {
  const double v = e.violation();
  if (v > 0.0 || !e.ok || e.objectives.size() != objectives) return std::vector<double>(objectives, kInfeasibleFitness + v);
  return e.objectives;
}

namespace {

// The archive's front, kept up to date batch by batch: the front of all
// points equals the front of (the previous front + the new points), since a
// point once dominated never returns, so each update sorts only those.
class ArchiveFront {
 public:
  explicit ArchiveFront(const std::vector<FrontPoint>& archive) : archive_(archive) {}
  void update() {
    std::vector<std::size_t> cand = front_;
    for (; seen_ < archive_.size(); ++seen_)
      if (archive_[seen_].evaluation.ok && archive_[seen_].evaluation.feasible()) {
        cand.push_back(seen_);
        ++feasible_;
      }
    std::vector<std::vector<double>> pts;
    for (std::size_t i : cand) pts.push_back(archive_[i].evaluation.objectives);
    std::vector<std::size_t> next;
    for (std::size_t j : non_dominated(pts)) next.push_back(cand[j]);
    front_ = std::move(next);
  }
  std::size_t size() const { return front_.size(); }
  long feasible() const { return feasible_; }
  /// The points, by the first objective (then the others) ascending.
  std::vector<FrontPoint> points() const {
    std::vector<FrontPoint> f;
    for (std::size_t i : front_) f.push_back(archive_[i]);
    std::stable_sort(f.begin(), f.end(), [](const FrontPoint& a, const FrontPoint& b) {
      return a.evaluation.objectives < b.evaluation.objectives;
    });
    return f;
  }

 private:
  const std::vector<FrontPoint>& archive_;
  std::vector<std::size_t> front_;  ///< archive indices, in archive order
  std::size_t seen_ = 0;
  long feasible_ = 0;
};

}  // namespace

ParetoResult nsga2_optimize(const Problem& p, const Nsga2Options& o, const BatchEvaluator& eval,
                            const GenerationCallback& on_generation) {
  if (auto e = o.validate(); !e.empty()) throw ConfigError(e);
  const std::size_t nobj = p.objective_count();
  if (nobj < 2) throw ConfigError("nsga2: the problem has " + std::to_string(nobj) + " objective; a front needs >= 2");
  if (p.dimension() < 1) throw ConfigError("nsga2: the problem has no decision variables");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<FrontPoint> archive;
  ArchiveFront front(archive);
  PagmoNsga2Job job;
  job.lower = p.lower_bounds();
  job.upper = p.upper_bounds();
  job.objectives = nobj;
  job.population = static_cast<std::size_t>(o.population);
  job.generations = o.generations;
  job.crossover = o.crossover;
  job.eta_crossover = o.eta_crossover;
  job.mutation = o.mutation > 0 ? o.mutation : 1.0 / static_cast<double>(p.dimension());
  job.eta_mutation = o.eta_mutation;
  // pagmo's seeds are 32 bits; both derive from the one recorded seed.
  const auto seed32 = [&](const char* purpose) {
    return static_cast<unsigned>(derive_seed(o.seed, purpose, 0) & 0xffffffffu);
  };
  job.population_seed = seed32("nsga2-population");
  job.algorithm_seed = seed32("nsga2");
  // The batch: every decision vector pagmo hands over, scored by the
  // BatchEvaluator in one call, each evaluation kept in the archive.
  job.batch = [&](const std::vector<double>& dvs) {
    const std::size_t dim = p.dimension();
    const std::size_t n = dvs.size() / dim;
    std::vector<std::vector<double>> xs(n);
    for (std::size_t i = 0; i < n; ++i)
      xs[i].assign(dvs.begin() + static_cast<std::ptrdiff_t>(i * dim), dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim));
    const std::vector<Evaluation> es = eval.evaluate(p, xs);
    std::vector<double> fit;
    fit.reserve(n * nobj);
    for (std::size_t i = 0; i < n; ++i) {
      const std::vector<double> f = nsga2_fitness(es[i], nobj);
      fit.insert(fit.end(), f.begin(), f.end());
      archive.push_back({xs[i], es[i]});
    }
    return fit;
  };
  job.on_generation = [&](int g) {
    front.update();
    if (on_generation) on_generation(g, static_cast<long>(archive.size()), front.size());
  };
  pagmo_calls().nsga2(job);
  ParetoResult r;
  r.front = front.points();
  r.feasible = front.feasible();
  r.evaluations = static_cast<long>(archive.size());
  r.generations = o.generations;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace raisc
