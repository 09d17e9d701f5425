#pragma once
// Minimum-redundancy maximum-relevance feature selection (Peng et al., MID
// criterion): greedily add the feature maximising
//   I(f; class) - mean over selected s of I(f; s).
// Mutual information is estimated on a discretisation of each feature into
// `bins` equal-frequency bins (quantiles of the training values), with
// plug-in probabilities, in nats.
#include <vector>

namespace raisc {

/// x[sample][feature], labels 0..K-1. Returns the indices of the selected
/// features in selection order. Ties go to the lower index.
std::vector<int> mrmr_select(const std::vector<std::vector<double>>& x, const std::vector<int>& labels, int count,
                             int bins = 5);

/// Equal-frequency discretisation of one column into 0..bins-1.
std::vector<int> discretize_equal_frequency(const std::vector<double>& v, int bins);
/// Plug-in mutual information of two discrete variables [nats].
double mutual_information(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace raisc
