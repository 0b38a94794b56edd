#pragma once
// Vision configuration and per-frame results (included by vision/pipeline.h).

#include <opencv2/core.hpp>

#include <array>

#include "common/field.h"
#include "common/pattern.h"
#include "common/types.h"
#include "vision/colors.h"

namespace sb::vision {

/// Constant vision parameters (defaults match docs/paper-notes.md and the paper).
struct VisionConfig {
  ColorClasses colors;  ///< colour thresholds, by class name
  /// Robot-top patterns of the yellow and blue team (index TeamColor): sizes, team
  /// shape and ID shapes; a robot's top is at its pattern's robot_height_m.
  std::array<RobotPattern, 2> patterns{};
  BallParams ball;                   ///< ball radius: its centre is at ball.radius_m
  double ball_vmax_mps = 4.0;        ///< v_max of eq. (3)
  double period_s = 0.035;           ///< T of eq. (3)
  double exposure_s = 0.01;          ///< longest exposure: motion blur the shape test allows
  double robot_vmax_mps = 1.5;       ///< robot top speed plus margin (robot windows)
  double pair_tolerance_m = 0.008;   ///< |measured - pattern distance| accepted between shapes
  double seed_step_fraction = 0.25;  ///< seed grid step = fraction * r_ball (paper: r_ball/4)
  double patch_seed_fraction = 0.5;  ///< robot seed grid step = fraction * smallest shape side
  double ball_min_area = 0.3;        ///< smallest accepted area, fraction of pi r^2 (occlusion)
  double ball_max_area = 1.8;        ///< largest accepted area, fraction of the blurred disc
  double ball_min_axis = 0.25;       ///< smallest minor-axis std, fraction of r (disc: 0.5)
  double ball_edge_offset_px = 0.2;  ///< boundary pixel centres sit at r + this (threshold
                                     ///< dependent; the arc fit of a partly hidden ball uses it)
  double ball_occluded_area = 0.85;  ///< below this fraction of the usual area: arc fit
  double patch_min_area = 0.35;      ///< smallest shape area, fraction of the nominal one
  double patch_max_area = 2.2;       ///< largest shape area, fraction of the nominal one
  bool use_windows = true;           ///< false: every frame is a full-frame search
  /// Throws std::invalid_argument naming the bad field (a pattern naming a colour
  /// class `colors` lacks, a pattern whose ball is not `ball`, ...).
  void Validate() const;
};

/// The ball in one frame.
struct BallDetection {
  bool found = false;       ///< false: no ball-like region anywhere
  cv::Point2d px;           ///< sub-pixel centroid (OpenCV convention)
  Vec2 world;               ///< centre on the floor plane, mapped at the ball-centre height
  cv::Rect window;          ///< the search region of the successful (or last) pass
  cv::Rect dynamic_window;  ///< eq. (3) window tried first (empty on a full-frame-only frame)
  bool fallback = false;    ///< the full-frame search ran this frame
  int area_px = 0;          ///< region area
};

/// One robot in one frame.
struct RobotDetection {
  bool found = false;     ///< false: patches not found / not paired
  RobotId id;             ///< team and id (from the colours)
  cv::Point2d px;         ///< image point of the robot centre (at its top's height)
  Pose2 pose;             ///< robot centre and heading, fitted to the pattern's shapes
  cv::Rect window;        ///< dynamic window searched (empty: none, came from the full frame)
  bool fallback = false;  ///< found by the full-frame search
};

/// Everything one frame gave.
struct Detections {
  double time_s = 0;                              ///< capture time passed to Process
  BallDetection ball;                             ///< the ball
  std::array<RobotDetection, kNumRobots> robots;  ///< index RobotIndex
  double elapsed_ms = 0;                          ///< wall time spent in Process
  double ball_ms = 0;                             ///< part of it spent on the ball
  bool robot_fallback = false;                    ///< a robot full-frame search ran
  /// The search needed pixels outside the frame's valid tiles: nothing else here
  /// is meaningful and the pipeline kept its state; process a full frame instead.
  bool incomplete = false;
};

}  // namespace sb::vision
