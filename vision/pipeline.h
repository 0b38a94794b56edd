#pragma once
// The vision pipeline of section 2.1: one BGR frame in, ball and robot poses
// out. Keeps the last detections so the next frame searches dynamic windows.

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <vector>

#include "common/tile_mask.h"
#include "vision/ball_detector.h"
#include "vision/blobs.h"
#include "vision/calibration.h"
#include "vision/colors.h"
#include "vision/detections.h"
#include "vision/robot_detector.h"

namespace sb::vision {

/// Ball and robot detection across a sequence of frames.
class VisionPipeline {
 public:
  /// Validates the config (std::invalid_argument) and builds the colour table.
  VisionPipeline(const VisionConfig& config, Calibration calibration);
  /// Same, with a colour table built before for config.colors (shared read-only
  /// between pipelines; std::invalid_argument when built from other classes).
  VisionPipeline(const VisionConfig& config, Calibration calibration,
                 std::shared_ptr<const ColorTable> table);

  /// Processes one CV_8UC3 frame of the calibration's image size (else
  /// std::invalid_argument). The ball window is centred on
  /// `predicted_ball_px` when given, else on the last detection.
  /// `valid` (optional) marks the rendered tiles of a windowed frame: a search
  /// needing any other pixel returns Detections::incomplete and changes nothing.
  Detections Process(const cv::Mat& bgr, double time_s,
                     std::optional<cv::Point2d> predicted_ball_px = std::nullopt,
                     const TileMask* valid = nullptr);

  /// The windows the next Process call will search first (the ball's eq. (3)
  /// window and one per robot), or nullopt when it will search the whole frame
  /// (windows off, ball lost, or a robot missing last frame).
  std::optional<std::vector<cv::Rect>> PlannedWindows(
      std::optional<cv::Point2d> predicted_ball_px) const;

  /// Draws windows, detections, headings and (with `text`) the ids and a
  /// full-frame-search note onto a BGR image.
  void DrawOverlay(cv::Mat& bgr, const Detections& d, bool text = true) const;

  /// Forgets the last detections (the next frame is a full-frame search).
  void Reset();

  /// The calibration in use.
  const Calibration& calibration() const { return calib_; }
  /// The configuration in use.
  const VisionConfig& config() const { return config_; }
  /// The ball detector (eq. (3) window geometry).
  const BallDetector& ball_detector() const { return ball_; }
  /// The colour lookup table.
  const ColorTable& color_table() const { return *table_; }

 private:
  VisionConfig config_;
  Calibration calib_;
  std::shared_ptr<const ColorTable> table_;
  BallDetector ball_;
  RobotDetector robots_;
  BlobFinder finder_;
  std::optional<cv::Point2d> last_ball_px_;
  std::array<RobotDetection, kNumRobots> last_robots_{};
};

}  // namespace sb::vision
