#pragma once
// Test helper: draws exact synthetic frames (black pitch, white lines, an
// orange disc for the ball, robot tops with their patches) through a known
// camera model, so detector tests have exact ground truth without the renderer.

#include <opencv2/core.hpp>

#include <optional>
#include <utility>
#include <vector>

#include "common/field.h"
#include "common/types.h"
#include "vision/calibration.h"

namespace sb::vision::testing {

/// A pinhole camera looking down from `height_m` above the centre spot, tilted
/// by `tilt_deg` about world x, with radial distortion k1, k2 (OpenCV model).
Calibration TrueCamera(double height_m = 2.0, double tilt_deg = 0.0, double k1 = 0.0,
                       double k2 = 0.0, double fov_y_deg = 40.0);

/// Floor landmarks of the pitch (z = 0) and wall-top points (z = wall height)
/// seen by `cam`, as calibration point pairs with exact pixels.
std::vector<PointPair> Landmarks(const Calibration& cam, const FieldGeometry& field);

/// What to draw.
struct Scene {
  std::optional<Vec2> ball;                       ///< ball centre on the floor
  std::vector<std::pair<RobotId, Pose2>> robots;  ///< robots to draw
  Vec2 ball_blur{0, 0};  ///< ball displacement over the exposure (streak centred on ball)
};

/// Drawing imperfections.
struct Look {
  double noise_sigma = 0;  ///< Gaussian noise, 8-bit levels
  double gain = 1.0;       ///< global brightness (flicker)
  bool lines = true;       ///< draw white field lines
  unsigned seed = 1;       ///< noise seed
};

/// Draws `scene` as `cam` sees it (anti-aliased, sub-pixel placement).
cv::Mat Draw(const Calibration& cam, const Scene& scene, const Look& look = {},
             const FieldGeometry& field = {}, const RobotParams& robot = {},
             const BallParams& ball = {});

}  // namespace sb::vision::testing
