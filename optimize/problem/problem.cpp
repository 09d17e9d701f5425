#include "optimize/problem/problem.hpp"

#include <algorithm>

#include "core/parallel/bytes.hpp"

namespace raisc {

double Evaluation::violation() const {
  double v = 0.0;
  for (double g : constraints) v += std::max(0.0, g);
  return v;
}

bool better(const Evaluation& a, const Evaluation& b) {
  const double va = a.violation(), vb = b.violation();
  if (va == 0.0 && vb == 0.0) return a.objective < b.objective;
  if (va == 0.0) return true;
  if (vb == 0.0) return false;
  return va < vb;
}

std::vector<std::string> Problem::variable_names() const {
  std::vector<std::string> n;
  for (std::size_t i = 0; i < dimension(); ++i) n.push_back("x" + std::to_string(i));
  return n;
}

std::string Problem::evaluate_piece(const std::vector<double>& x, std::size_t) const {
  return evaluation_bytes(evaluate(x));
}

std::vector<std::string> Problem::evaluate_pieces(const std::vector<PieceRef>& refs) const {
  std::vector<std::string> out;
  out.reserve(refs.size());
  for (const PieceRef& r : refs) out.push_back(evaluate_piece(*r.x, r.k));
  return out;
}

Evaluation Problem::combine(const std::vector<double>&, const std::vector<std::string>& pieces) const {
  return evaluation_from_bytes(pieces.at(0));
}

std::string evaluation_bytes(const Evaluation& e) {
  ByteWriter w;
  w.put<double>(e.objective).put<std::uint8_t>(e.ok ? 1 : 0).put_text(e.status).put<std::uint64_t>(e.constraints.size());
  for (double g : e.constraints) w.put<double>(g);
  w.put<std::uint64_t>(e.objectives.size());
  for (double f : e.objectives) w.put<double>(f);
  return w.take();
}

Evaluation evaluation_from_bytes(const std::string& b) {
  ByteReader r(b);
  Evaluation e;
  e.objective = r.get<double>();
  e.ok = r.get<std::uint8_t>() != 0;
  e.status = r.get_text();
  e.constraints.resize(r.get<std::uint64_t>());
  for (double& g : e.constraints) g = r.get<double>();
  e.objectives.resize(r.get<std::uint64_t>());
  for (double& f : e.objectives) f = r.get<double>();
  return e;
}

}  // namespace raisc
