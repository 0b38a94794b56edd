#pragma once
// Local image scale (pixels per metre) across the image at a given object
// height, sampled once from the calibration so detectors can size windows and
// expected blob areas where the object actually is (perspective, distortion).

#include <opencv2/core.hpp>

#include <vector>

#include "vision/calibration.h"

namespace sb::vision {

/// Pixels per metre on a coarse grid of cells, for one object height.
class ScaleMap {
 public:
  /// Samples the scale at the centre of `cells_x` x `cells_y` cells.
  ScaleMap(const Calibration& calib, double height_m, int cells_x = 16, int cells_y = 12);
  /// Pixels per metre near pixel px (nearest cell; clamped to the image).
  double PxPerM(const cv::Point2d& px) const;
  /// The smallest scale anywhere (for full-frame seed spacing).
  double min_px_per_m() const { return min_; }

 private:
  cv::Size size_;
  int cx_, cy_;
  std::vector<double> scale_;
  double min_ = 0;
};

}  // namespace sb::vision
