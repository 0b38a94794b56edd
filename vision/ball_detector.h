#pragma once
// The paper's ball detector (section 2.1, steps 2-3, eq. (3)): a dynamic
// window around the predicted ball pixel, seeds on an r_ball/4 grid, region
// growing on the ball class, a sub-pixel centroid and a size/shape test; a
// full-frame search when the window holds no ball.

#include <optional>
#include <vector>

#include "vision/blobs.h"
#include "vision/calibration.h"
#include "vision/detections.h"
#include "vision/scale_map.h"

namespace sb::vision {

/// Finds the ball in one frame (stateless: the caller passes the window centre).
class BallDetector {
 public:
  /// Copies the config and calibration.
  BallDetector(const VisionConfig& config, const Calibration& calibration);

  /// Ball radius in pixels near pixel px (r_ball of eq. (3)).
  double RadiusPx(const cv::Point2d& px) const;

  /// Eq. (3): h = 2 r_ball + 2 v_max T, in pixels near px.
  double WindowSidePx(const cv::Point2d& px) const;

  /// The dynamic window centred on px, clipped to the image.
  cv::Rect WindowAt(const cv::Point2d& px) const;

  /// Searches the window around `centre` (when given and windows are on),
  /// then the full frame if that found nothing.
  BallDetection Detect(BlobFinder* finder, std::optional<cv::Point2d> centre) const;

  /// True when the blob's area and shape fit a (possibly blurred or partly
  /// hidden) ball at its position.
  bool IsBallLike(const Blob& b) const;

 private:
  std::optional<int> Select(const BlobFinder& finder, const std::vector<int>& ids,
                            std::optional<cv::Point2d> centre) const;
  BallDetection Finish(const BlobFinder& finder, int index) const;
  // Centre of a partly hidden ball: a circle of the known radius fitted to
  // the visible arc of the boundary (the occluding edge is left out).
  cv::Point2d FitVisibleArc(const std::vector<cv::Point2f>& boundary, cv::Point2d start,
                            double r) const;

  VisionConfig config_;
  Calibration calib_;
  ScaleMap scale_;
  ColorClass ball_class_;  ///< id of the "ball" colour class
};

}  // namespace sb::vision
