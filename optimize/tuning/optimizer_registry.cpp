#include "optimize/tuning/optimizer_registry.hpp"

#include "optimize/algorithm/nlopt_optimizer.hpp"
#include "optimize/algorithm/pso.hpp"
#include "optimize/evaluation/batch_evaluator.hpp"
#include "optimize/tuning/tune_controller.hpp"

namespace raisc {

const std::vector<OptimizerKind>& optimizer_kinds() {
  static const std::vector<OptimizerKind> v = {
      {"pso", "particle swarm (MATLAB particleswarm's scheme, feasibility rules), batch-parallel",
       [](const std::string&) { return std::string(); },
       [](const Problem& p, const TuneOptions& o, const IterationCallback& cb) {
         PsoOptions po = o.pso;
         po.seed = o.seed;
         return pso_optimize(p, po, BatchEvaluator(o.threads, o.ranks, o.load, o.batcher), cb);
       }},
      {"nlopt:", "any NLopt algorithm by name (e.g. nlopt:GN_ISRES, nlopt:LN_COBYLA), budget evaluations",
       [](const std::string& spec) {
         NloptOptions no;
         no.algorithm = spec.substr(6);
         return no.validate();
       },
       [](const Problem& p, const TuneOptions& o, const IterationCallback& cb) {
         NloptOptions no;
         no.algorithm = o.optimizer.substr(6);
         no.seed = o.seed;
         no.max_evaluations = o.budget > 0 ? o.budget : static_cast<long>(o.pso.swarm) * o.pso.iterations;
         no.time_budget_s = o.pso.time_budget_s;
         return nlopt_optimize(p, no, cb, BatchEvaluator(o.threads, o.ranks, o.load, o.batcher));
       }},
  };
  return v;
}

const OptimizerKind* find_optimizer_kind(const std::string& spec) {
  for (const auto& k : optimizer_kinds()) {
    const bool family = !k.name.empty() && k.name.back() == ':';
    if (family ? spec.rfind(k.name, 0) == 0 : spec == k.name) return &k;
  }
  return nullptr;
}

std::string optimizer_choices() {
  std::string s;
  for (const auto& k : optimizer_kinds()) s += (s.empty() ? "" : " or ") + k.name + (k.name.back() == ':' ? "NAME" : "");
  return s;
}

}  // namespace raisc
