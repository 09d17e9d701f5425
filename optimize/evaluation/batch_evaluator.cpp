#include "optimize/evaluation/batch_evaluator.hpp"

#include <omp.h>

namespace raisc {

int BatchEvaluator::threads() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

std::vector<std::string> BatchEvaluator::map(std::size_t n, const TaskFunction& run) const {
  return map_tasks(ranks_ ? *ranks_ : Ranks::self(), n, threads(), run, load_);
}

std::vector<std::string> BatchEvaluator::pieces(const Problem& p, const std::vector<double>& x) const {
  return map(p.pieces(), [&](std::size_t k) { return p.evaluate_piece(x, k); });
}

std::vector<Evaluation> BatchEvaluator::evaluate(const Problem& p, const std::vector<std::vector<double>>& xs) const {
  const std::size_t k = p.pieces();
  const auto pieces = map(xs.size() * k, [&](std::size_t t) { return p.evaluate_piece(xs[t / k], t % k); });
  std::vector<Evaluation> out;
  out.reserve(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i)
    out.push_back(p.combine(xs[i], std::vector<std::string>(pieces.begin() + static_cast<long>(i * k),
                                                            pieces.begin() + static_cast<long>((i + 1) * k))));
  return out;
}

}  // namespace raisc
