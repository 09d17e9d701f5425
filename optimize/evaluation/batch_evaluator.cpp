#include "optimize/evaluation/batch_evaluator.hpp"

#include <exception>
#include <omp.h>

namespace raisc {

int BatchEvaluator::threads() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

std::vector<Evaluation> BatchEvaluator::evaluate(const Problem& p, const std::vector<std::vector<double>>& xs) const {
  std::vector<Evaluation> out(xs.size());
  std::vector<std::exception_ptr> errors(xs.size());
  const long n = static_cast<long>(xs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads())
  for (long i = 0; i < n; ++i) {
    try {
      out[static_cast<std::size_t>(i)] = p.evaluate(xs[static_cast<std::size_t>(i)]);
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace raisc
