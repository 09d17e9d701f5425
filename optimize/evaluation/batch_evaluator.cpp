#include "optimize/evaluation/batch_evaluator.hpp"

#include <omp.h>

#include <algorithm>

#include "core/parallel/bytes.hpp"

namespace raisc {

int BatchEvaluator::threads() const { return threads_ > 0 ? threads_ : omp_get_max_threads(); }

std::vector<std::string> BatchEvaluator::map(std::size_t n, const TaskFunction& run) const {
  if (batcher_) return batcher_->map(n, run);
  return map_tasks(ranks_ ? *ranks_ : Ranks::self(), n, threads(), run, load_);
}

namespace {

/// The pieces (x_i, k) of a batch, evaluated in groups of the problem's
/// piece_group (Problem::evaluate_pieces: simulator lanes), each group a
/// task. Groups run realisation by realisation (k outer), so a group's lanes
/// share their road; the grouping depends on the batch alone, never on the
/// thread or rank count, and each piece's bytes are the same in any group.
std::vector<std::string> grouped_pieces(const BatchEvaluator& eval, const Problem& p,
                                        const std::vector<const std::vector<double>*>& xs) {
  const std::size_t k = p.pieces(), n = xs.size() * k, g = std::max<std::size_t>(1, p.piece_group());
  if (g == 1)
    return eval.map(n, [&](std::size_t t) { return p.evaluate_piece(*xs[t / k], t % k); });
  // Piece t = i k + j in realisation-major order: position j n_x + i.
  std::vector<Problem::PieceRef> order(n);
  std::vector<std::size_t> where(n);
  for (std::size_t j = 0, pos = 0; j < k; ++j)
    for (std::size_t i = 0; i < xs.size(); ++i, ++pos) {
      order[pos] = {xs[i], j};
      where[pos] = i * k + j;
    }
  const std::size_t groups = (n + g - 1) / g;
  const auto bytes = eval.map(groups, [&](std::size_t q) {
    const std::vector<Problem::PieceRef> refs(order.begin() + static_cast<long>(q * g),
                                              order.begin() + static_cast<long>(std::min(n, (q + 1) * g)));
    ByteWriter w;
    for (const std::string& piece : p.evaluate_pieces(refs)) w.put_text(piece);
    return w.take();
  });
  std::vector<std::string> out(n);
  for (std::size_t q = 0; q < groups; ++q) {
    ByteReader r(bytes[q]);
    for (std::size_t pos = q * g; pos < std::min(n, (q + 1) * g); ++pos) out[where[pos]] = r.get_text();
  }
  return out;
}

}  // namespace

std::vector<std::string> BatchEvaluator::pieces(const Problem& p, const std::vector<double>& x) const {
  return grouped_pieces(*this, p, {&x});
}

std::vector<Evaluation> BatchEvaluator::evaluate(const Problem& p, const std::vector<std::vector<double>>& xs) const {
  const std::size_t k = p.pieces();
  std::vector<const std::vector<double>*> ptrs;
  for (const auto& x : xs) ptrs.push_back(&x);
  const auto pieces = grouped_pieces(*this, p, ptrs);
  std::vector<Evaluation> out;
  out.reserve(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i)
    out.push_back(p.combine(xs[i], std::vector<std::string>(pieces.begin() + static_cast<long>(i * k),
                                                            pieces.begin() + static_cast<long>((i + 1) * k))));
  return out;
}

}  // namespace raisc
