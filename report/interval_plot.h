#pragma once
// Line plots of estimates with their confidence intervals against a parameter
// (goal rate against noise or latency, for each controller).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace sb::report {

/// One point: an estimate and its interval at x.
struct IntervalPoint {
  double x = 0.0;        ///< parameter value
  double mean = 0.0;     ///< estimate
  double lo = 0.0;       ///< lower bound of the interval
  double hi = 0.0;       ///< upper bound of the interval
  bool interval = true;  ///< false: no interval to draw (n too small), the point alone
};

/// One line of the plot.
struct IntervalSeries {
  std::string label;                  ///< legend text
  std::vector<IntervalPoint> points;  ///< in x order
};

/// A plot of each series (point, interval bar unless !interval, connecting line), x from 0.
cv::Mat DrawIntervalPlot(const std::vector<IntervalSeries>& series, const std::string& x_label,
                         const std::string& y_label);

}  // namespace sb::report
