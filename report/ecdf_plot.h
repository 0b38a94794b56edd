#pragma once
// Empirical distribution functions of several samples in one plot (time to posture
// of each controller and gain set): the share of trials done by each time.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::report {

/// One sample to draw.
struct EcdfSeries {
  std::string label;           ///< legend text
  std::vector<double> values;  ///< the sample (values at the cap count as not reached)
  bool dashed = false;         ///< draw dashed (e.g. the paper's gains)
};

/// Step curves of the share of each sample <= x, for x in [0, x_max]; values >= x_max
/// never reach the curve (a drill's failures at its time limit).
cv::Mat DrawEcdfPlot(const std::vector<EcdfSeries>& series, const std::string& x_label,
                     double x_max);

}  // namespace sb::report
