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
  /// Samples the scale at the centre of `cells_x` x `cells_y` cells. Throws
  /// std::invalid_argument when the calibration gives no finite positive scale at a
  /// cell (a degenerate map, or a camera that cannot see that part of the image).
  ScaleMap(const Calibration& calib, double height_m, int cells_x = 16, int cells_y = 12);
  /// Pixels per metre near pixel px (nearest cell; clamped to the image, any px).
  double PxPerM(const cv::Point2d& px) const;
  /// The largest scale over the cells that `r` touches (the whole image when r is
  /// empty): the biggest a blob found inside r can look.
  double MaxPxPerM(const cv::Rect& r) const;
  /// The smallest scale anywhere (for full-frame seed spacing).
  double min_px_per_m() const { return min_; }

 private:
  cv::Size size_;
  int cx_, cy_;
  std::vector<double> scale_;
  double min_ = 0;
};

}  // namespace sb::vision
