#include "optimize/problem/problem.hpp"

#include <algorithm>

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

}  // namespace raisc
