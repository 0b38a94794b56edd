#pragma once
// Forest plots: one row per estimate (an ablation's main effects and interactions), a
// point with its confidence interval on a common axis, and the line of no effect.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::report {

/// One row: an estimate and its interval.
struct ForestRow {
  std::string label;     ///< "arrival_cm 1.7 vs 1"
  double mean = 0.0;     ///< estimate
  double lo = 0.0;       ///< lower bound
  double hi = 0.0;       ///< upper bound
  bool interval = true;  ///< false: no interval (n too small), the point alone, "(n too small)"
};

/// The rows top to bottom, intervals whose bounds exclude 0 drawn bold. Throws
/// std::invalid_argument when a value is not finite or there are no rows.
cv::Mat DrawForestPlot(const std::vector<ForestRow>& rows, const std::string& x_label,
                       const std::string& title);

}  // namespace sb::report
