#pragma once
// Robot poses from the coloured shapes on each robot's top, as a team's
// pattern file lays them out (common/pattern.h). A blob of the team colour
// anchors each robot; the ID shapes that fit around it at the pattern's
// distances give the id, and a rigid fit of every shape centre to the pattern
// gives the centre and heading. Centroids are mapped to the world at the
// robot-top height, so the fit is on the floor plane and tilt or lens
// distortion do not bias it. soccerbench's default pattern (a team square
// behind the centre, one ID square ahead) reduces to the midpoint of the two
// squares and the direction team -> ID square.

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
  /// Copies the config and calibration; resolves the patterns' colour names
  /// (std::invalid_argument when one is missing from config.colors).
  RobotDetector(const VisionConfig& config, const Calibration& calibration);

  /// Dynamic window around a robot's last pose: half-diagonal plus the
  /// distance it can drive in one period, in pixels.
  cv::Rect WindowAt(const Pose2& last, TeamColor team) const;

  /// Searches each previously found robot's window, then the full frame when
  /// any robot is still missing (or when windows are off).
  std::array<RobotDetection, kNumRobots> Detect(
      BlobFinder* finder, const std::array<RobotDetection, kNumRobots>& last) const;

 private:
  struct Shape {
    ColorClass color = kNoClass;
    Vec2 offset;  // robot frame
  };
  struct Limits {
    double min_side_m = 0, max_side_m = 0;  // squares of the shapes' areas
    double min_minor_m = 0;                 // thinnest shape
    bool used = false;
  };
  struct Team {
    TeamColor color = TeamColor::kYellow;
    double top_m = 0, size_m = 0;
    ColorClass team_class = kNoClass;
    Shape team;
    std::array<std::vector<Shape>, kRobotsPerTeam> ids;
    std::array<Limits, kMaxColorClasses + 1> limits{};  // per colour class
    unsigned mask = 0;                                  // classes this team's shapes use
    ScaleMap scale;
  };
  struct Candidate;

  // Fits every team's pattern to the unused blobs in `ids`; fills *out for robots
  // not yet found, marking their blobs in *used; returns how many were added.
  int Fit(const BlobFinder& finder, const std::vector<int>& ids, std::vector<bool>* used,
          std::array<RobotDetection, kNumRobots>* out) const;
  bool ShapeLike(const Team& t, const Blob& b) const;

  VisionConfig config_;
  Calibration calib_;
  std::vector<Team> teams_;     // index TeamColor
  unsigned mask_ = 0;           // every class any pattern uses
  double min_minor_m_ = 0;      // smallest shape extent of both patterns (seed spacing)
  double max_side_m_ = 0;       // largest shape (square of its area) of both patterns
  double patch_step_full_ = 0;  // full-frame seed spacing, pixels
};

}  // namespace sb::vision
