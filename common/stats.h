#pragma once
// Order statistics shared by the match metrics and the experiment summaries.

#include <vector>

namespace sb {

/// The q-quantile (0..1) of a sample by linear interpolation (type 7); 0 when empty.
double Quantile(std::vector<double> x, double q);

}  // namespace sb
