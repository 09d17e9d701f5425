#pragma once
// The optimisers a tuning can use, by name: `tune.optimizer` / --optimizer
// accept exactly these (pso, or nlopt:NAME for any NLopt algorithm NLopt
// knows). A new optimiser is an entry in optimizer_registry.cpp and its
// algorithm under optimize/algorithm/ (docs/architecture.md).
#include <functional>
#include <string>
#include <vector>

#include "optimize/algorithm/optimization_result.hpp"
#include "optimize/problem/problem.hpp"

namespace raisc {

struct TuneOptions;

struct OptimizerKind {
  std::string name;    ///< "pso", or a family prefix ending in ':' ("nlopt:")
  std::string doc;
  /// The rule broken by `spec` (the whole optimizer text), "" if none.
  std::function<std::string(const std::string& spec)> validate;
  std::function<OptimizationResult(const Problem&, const TuneOptions&, const IterationCallback&)> run;
};

const std::vector<OptimizerKind>& optimizer_kinds();
/// The kind `spec` names (exactly, or by its family prefix); nullptr if none.
const OptimizerKind* find_optimizer_kind(const std::string& spec);
/// "pso or nlopt:NAME" for messages.
std::string optimizer_choices();

}  // namespace raisc
