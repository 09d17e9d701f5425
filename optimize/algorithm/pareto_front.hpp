#pragma once
// Non-dominated filtering and the hypervolume of a front, all objectives
// minimised. Both are pagmo2's (pagmo/utils/multi_objective.hpp,
// pagmo/utils/hypervolume.hpp: exact in 2 and 3 objectives, WFG beyond),
// wrapped with the rules raisc's fronts need: exact duplicates kept once,
// points that do not strictly dominate the reference point contribute no
// volume (pagmo throws on them).
#include <cstddef>
#include <vector>

namespace raisc {

/// a dominates b: a <= b in every objective and < in one.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

/// Indices of the non-dominated points of `points` (equal sizes, finite),
/// in their order; of several equal points only the first.
std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& points);

/// Volume dominated by `points` and bounded by `reference` (the Lebesgue
/// measure of the union of the boxes [p, reference]); points not strictly
/// better than the reference in every objective add nothing. 0 for none.
double hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference);

}  // namespace raisc
