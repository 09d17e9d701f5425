// libraisc_pagmo.so: the pagmo2 calls of optimize/algorithm/pagmo_calls.hpp,
// a module loaded on first use (not linked into raisc; see that header).
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include "optimize/algorithm/pagmo_calls.hpp"

namespace raisc {
namespace {

// pagmo's view of the problem: bounds and the number of objectives. Its
// fitness is only a fallback (pagmo evaluates through the batch below); it
// scores x the same way.
struct Problem {
  const PagmoNsga2Job* job = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return job->batch(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {job->lower, job->upper}; }
  pagmo::vector_double::size_type get_nobj() const { return job->objectives; }
  std::string get_name() const { return "raisc problem"; }
};

// The batch: every decision vector pagmo hands over, scored in one call.
struct Batch {
  const PagmoNsga2Job* job = nullptr;
  pagmo::vector_double operator()(const pagmo::problem&, const pagmo::vector_double& dvs) const {
    return job->batch(dvs);
  }
  std::string get_name() const { return "raisc batch evaluator"; }
};

void nsga2(const PagmoNsga2Job& job) {
  const pagmo::problem prob{Problem{&job}};
  const pagmo::bfe batch{Batch{&job}};
  pagmo::population pop{prob, batch, static_cast<pagmo::population::size_type>(job.population), job.population_seed};
  pagmo::nsga2 algo{1u, job.crossover, job.eta_crossover, job.mutation, job.eta_mutation, job.algorithm_seed};
  algo.set_bfe(batch);
  if (job.on_generation) job.on_generation(0);
  for (int g = 1; g <= job.generations; ++g) {
    pop = algo.evolve(pop);
    if (job.on_generation) job.on_generation(g);
  }
}

bool pareto_dominance(const std::vector<double>& a, const std::vector<double>& b) {
  return pagmo::pareto_dominance(a, b);
}

std::vector<std::size_t> first_front(const std::vector<std::vector<double>>& points) {
  // Two objectives: pagmo's O(N log N) front; more: its fast non-dominated sorting.
  const auto first = points.front().size() == 2 ? pagmo::non_dominated_front_2d(points)
                                                : std::get<0>(pagmo::fast_non_dominated_sorting(points)).at(0);
  return {first.begin(), first.end()};
}

double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference) {
  return pagmo::hypervolume(points, true).compute(reference);
}

const PagmoCalls kCalls{PagmoCalls::kAbi, &nsga2, &pareto_dominance, &first_front, &hypervolume};

}  // namespace
}  // namespace raisc

extern "C" __attribute__((visibility("default"))) const raisc::PagmoCalls* raisc_pagmo_calls() {
  return &raisc::kCalls;
}
