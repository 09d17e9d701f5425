#pragma once
// pagmo2 (Debian libpagmo-dev) behind one door. The few things raisc asks
// of pagmo (NSGA-II's generations, the first non-dominated front, Pareto
// dominance, the hypervolume) live in a module, libraisc_pagmo.so
// (pagmo_module/pagmo_module.cpp), that pagmo_calls() loads on first use
// (dlopen). Linked into raisc, libpagmo's static initialisers (the tables of
// its benchmark problems, some 16 MB written at load) cost every process
// about 30 ms, a third of a default `raisc simulate` (perf stat, 2-core VM);
// now only a run that builds a front pays them.
//
// The types crossing the door are the standard library's: the module and
// raisc are built by one compiler in one build (kAbi guards a stale module).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace raisc {

/// One NSGA-II run (pagmo::nsga2 evolving one population, one generation per
/// evolve call, every fitness through `batch`).
struct PagmoNsga2Job {
  std::vector<double> lower, upper;  ///< box bounds; their size is the dimension
  std::size_t objectives = 2;
  std::size_t population = 40;
  int generations = 0;
  double crossover = 0.95, eta_crossover = 10.0, mutation = 0.0, eta_mutation = 20.0;
  unsigned population_seed = 0, algorithm_seed = 0;  ///< pagmo's 32-bit seeds
  /// Fitness of n decision vectors (dvs: n x dimension, row by row) as
  /// n x objectives values, row by row.
  std::function<std::vector<double>(const std::vector<double>& dvs)> batch;
  /// Called after the initial population (0) and after each generation.
  std::function<void(int generation)> on_generation;
};

/// The module's entry points.
struct PagmoCalls {
  static constexpr std::uint32_t kAbi = 1;  ///< bump with any change to this header
  std::uint32_t abi = 0;
  void (*nsga2)(const PagmoNsga2Job& job) = nullptr;
  /// pagmo::pareto_dominance (minimisation; a and b of one size).
  bool (*pareto_dominance)(const std::vector<double>& a, const std::vector<double>& b) = nullptr;
  /// Indices of the first non-dominated front (pagmo's, unsorted; >= 2 points).
  std::vector<std::size_t> (*first_front)(const std::vector<std::vector<double>>& points) = nullptr;
  /// pagmo::hypervolume of points that all dominate the reference (>= 2 objectives).
  double (*hypervolume)(const std::vector<std::vector<double>>& points, const std::vector<double>& reference) = nullptr;
};

/// The loaded module's calls (loaded once, thread-safe). Looks for
/// libraisc_pagmo.so at $RAISC_PAGMO_MODULE, beside the executable, at
/// <executable>/../<libdir>/raisc/, at the configured install prefix and in
/// the build tree; throws std::runtime_error naming each path tried and
/// dlopen's reason when none loads.
const PagmoCalls& pagmo_calls();

}  // namespace raisc

/// The module's one exported symbol.
extern "C" const raisc::PagmoCalls* raisc_pagmo_calls();
