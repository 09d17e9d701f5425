#pragma once
// Constraints over road realisations (docs/tuning.md "Robust tuning"):
// each constraint g_j (g <= 0 is met) is evaluated on every realisation and
// aggregated as the user chooses:
//   worst       the largest g_j over the N realisations (met on every road;
//               the paper's method is this with N = 1);
//   quantile:q  the ceil(q N)-th smallest g_j: met on at least ceil(q N) of
//               the N roads, i.e. at most N - ceil(q N) may violate it
//               (q in (0, 1]; quantile:1 is worst).
// Statements about new roads come from verification on M fresh roads, not
// from the tuning roads (a tuned design is fitted to them): with v of M
// roads violating, the violation probability is below the Clopper-Pearson
// upper bound with the stated confidence; with v = 0 that bound is
// 1 - (1 - c)^(1/M), so 95 % confidence of a violation probability below
// 5 % needs M >= ln(0.05) / ln(0.95) = 59 violation-free roads.
#include <string>
#include <vector>

namespace raisc {

struct ConstraintAggregate {
  double q = 1.0;  ///< 1: worst case

  /// "worst" or "quantile:Q"; ConfigError naming the text and the rule.
  static ConstraintAggregate parse(const std::string& text);
  std::string text() const;
  /// Realisations whose g must be <= 0 for the aggregate to be (ceil(q N)).
  int required(int n) const;
  /// The aggregate of one constraint's values over the realisations.
  double apply(std::vector<double> g) const;
};

/// Clopper-Pearson upper bound of a probability from v events in m trials
/// at `confidence` (one-sided): the p with P(Binomial(m, p) <= v) = 1 - c;
/// 1 when v = m. m >= 1, 0 <= v <= m.
double violation_upper_bound(int v, int m, double confidence = 0.95);

/// Fresh roads, all violation-free, needed for `confidence` that the
/// violation probability is below eps: ceil(ln(1 - c) / ln(1 - eps)).
int roads_for_confidence(double eps, double confidence = 0.95);

}  // namespace raisc
