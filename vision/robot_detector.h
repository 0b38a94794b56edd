#pragma once
// Robot poses from the colour patches on each robot's top: a team patch
// (yellow/blue) behind the centre and an ID patch (red/green/magenta) ahead
// of it. Both centroids are mapped to the world at the robot-top height, so
// the heading (team -> ID patch) is measured on the floor plane and tilt or
// lens distortion do not bias it.

#include <array>
#include <vector>

#include "vision/blobs.h"
#include "vision/calibration.h"
#include "vision/detections.h"
#include "vision/scale_map.h"

namespace sb::vision {

/// Finds the six robots (stateless: the caller passes the last detections).
class RobotDetector {
 public:
  /// Copies the config and calibration.
  RobotDetector(const VisionConfig& config, const Calibration& calibration);

  /// Dynamic window around a robot's last pose: half-diagonal plus the
  /// distance it can drive in one period, in pixels.
  cv::Rect WindowAt(const Pose2& last) const;

  /// Searches each previously found robot's window, then the full frame when
  /// any robot is still missing (or when windows are off).
  std::array<RobotDetection, kNumRobots> Detect(
      BlobFinder* finder, const std::array<RobotDetection, kNumRobots>& last) const;

 private:
  // Pairs team and ID blobs (greedy on |distance - 2 offset|); fills *out for
  // robots not yet found, marking their blobs in *used; returns how many were added.
  int Pair(const BlobFinder& finder, const std::vector<int>& ids, std::vector<bool>* used,
           std::array<RobotDetection, kNumRobots>* out) const;
  bool IsPatchLike(const Blob& b) const;

  VisionConfig config_;
  Calibration calib_;
  ScaleMap scale_;
  double top_m_;
};

}  // namespace sb::vision
