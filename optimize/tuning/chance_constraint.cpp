#include "optimize/tuning/chance_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <boost/math/special_functions/beta.hpp>

#include "core/config/config_error.hpp"

namespace raisc {

ConstraintAggregate ConstraintAggregate::parse(const std::string& text) {
  if (text == "worst") return {1.0};
  const std::string prefix = "quantile:";
  if (text.rfind(prefix, 0) == 0) {
    const std::string v = text.substr(prefix.size());
    char* end = nullptr;
    const double q = std::strtod(v.c_str(), &end);
    if (!v.empty() && end && *end == '\0' && q > 0 && q <= 1) return {q};
  }
  throw ConfigError("aggregate " + shown_value(text) + ": must be worst or quantile:Q with Q in (0, 1] (e.g. quantile:0.95)");
}

std::string ConstraintAggregate::text() const {
  if (q >= 1) return "worst";
  std::ostringstream os;
  os << "quantile:" << q;
  return os.str();
}

int ConstraintAggregate::required(int n) const {
  // ceil(q n) without the rounding of q n a hair above an integer (0.95 x 20).
  return std::clamp(static_cast<int>(std::ceil(q * n - 1e-9)), 1, n);
}

double ConstraintAggregate::apply(std::vector<double> g) const {
  if (g.empty()) throw ConfigError("constraint aggregate: no realisation");
  const int k = required(static_cast<int>(g.size()));
  std::nth_element(g.begin(), g.begin() + (k - 1), g.end());
  return g[static_cast<std::size_t>(k - 1)];
}

double violation_upper_bound(int v, int m, double confidence) {
  if (m < 1 || v < 0 || v > m) throw ConfigError("violation bound: needs 0 <= v <= m, m >= 1");
  if (v == m) return 1.0;
  // P(Bin(m, p) <= v) = 1 - c  <=>  p = the c-quantile of Beta(v + 1, m - v).
  return boost::math::ibeta_inv(static_cast<double>(v + 1), static_cast<double>(m - v), confidence);
}

int roads_for_confidence(double eps, double confidence) {
  return static_cast<int>(std::ceil(std::log(1.0 - confidence) / std::log(1.0 - eps) - 1e-9));
}

}  // namespace raisc
