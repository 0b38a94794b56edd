#pragma once
// Trajectory logging and the orbit plot (the paper's Figure 5): the pitch
// drawn from above, robot orbits per team, the ball's path, the predicted
// ball points and the goals.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field.h"
#include "match/observer.h"

namespace sb::report {

using match::FrameInfo;

/// One frame of a trajectory log.
struct TrajectorySample {
  double time_s = 0.0;                           ///< capture time
  Vec2 ball;                                     ///< true ball
  Vec2 ball_predicted;                           ///< predictor at time + latency
  std::optional<Vec2> ball_measured;             ///< measured ball
  std::array<Pose2, kNumRobots> robots{};        ///< true poses
  std::array<bool, kNumRobots> active{};         ///< robot on the pitch
  std::array<Pose2, kNumRobots> targets{};       ///< target poses
  std::array<const char*, kNumRobots> phases{};  ///< skill phases
  int score_yellow = 0;                          ///< score so far
  int score_blue = 0;                            ///< score so far
};

/// Records every frame (optionally only inside [t0, t1]).
class TrajectoryRecorder : public match::MatchObserver {
 public:
  /// Records frames with t0 <= time <= t1.
  explicit TrajectoryRecorder(double t0 = 0.0, double t1 = 1e300) : t0_(t0), t1_(t1) {}
  /// Per frame.
  void OnFrame(const FrameInfo& info) override;
  /// Goals.
  void OnGoal(double time_s, TeamColor scorer, Vec2 ball) override;
  /// Restarts split the orbits (no line across a teleport).
  void OnRestart(double time_s, bool kickoff) override;

  /// The samples.
  const std::vector<TrajectorySample>& samples() const { return samples_; }
  /// Indices of samples that start a new segment (after a restart).
  const std::vector<std::size_t>& breaks() const { return breaks_; }
  /// Goals in range: time, scorer, ball position.
  const std::vector<std::tuple<double, TeamColor, Vec2>>& goals() const { return goals_; }

 private:
  double t0_, t1_;
  std::vector<TrajectorySample> samples_;
  std::vector<std::size_t> breaks_;
  std::vector<std::tuple<double, TeamColor, Vec2>> goals_;
};

/// Writes the log as CSV (one row per frame) atomically.
void WriteTrajectoryCsv(const std::string& path, const TrajectoryRecorder& rec);

/// Maps world metres to plot pixels (top view, +y up).
struct FieldView {
  double px_per_m = 500.0;  ///< scale
  double margin_m = 0.15;   ///< border around the walls and goals
  /// Image size for the field.
  cv::Size ImageSize(const FieldGeometry& f) const;
  /// Pixel of a world point.
  cv::Point2d ToPixel(const FieldGeometry& f, Vec2 p) const;
};

/// Draws the pitch (carpet, walls, lines, goals, corner triangles) into a new image.
cv::Mat DrawField(const FieldGeometry& f, const FieldView& view);

class TextLayer;

/// Draws a robot (square body, team patch, heading) at its pose; its id goes
/// through `text` when given (so it covers no other label).
void DrawRobot(cv::Mat& img, const FieldGeometry& f, const FieldView& view,
               const RobotParams& robot, RobotId id, const Pose2& pose, TextLayer* text = nullptr);

/// The orbit plot of the frames in [t0, t1] as one panel (the paper's Figure 5):
/// orbits, ball path, predicted ball points, goals, legend. `label_boxes` (optional)
/// receives the box of every text drawn; none covers another.
cv::Mat DrawOrbitPlot(const TrajectoryRecorder& rec, const FieldGeometry& f,
                      const RobotParams& robot, const BallParams& ball, const std::string& title,
                      double t0 = 0.0, double t1 = 1e300,
                      std::vector<cv::Rect>* label_boxes = nullptr);

/// Goal panels of DrawMatchPlot at most, and the seconds before a goal each shows.
inline constexpr int kMaxGoalPanels = 6;
inline constexpr double kGoalWindowS = 20.0;

/// The picture of a whole match: the ball's occupancy over all frames (a heat map,
/// goals marked) beside small orbit panels of the build-up of each of the first
/// kMaxGoalPanels goals (the kGoalWindowS before it, or from the previous goal when
/// that was later), each titled with the goal's time, scorer and the score after it;
/// without a goal, one panel of the last kGoalWindowS. `label_boxes` as DrawOrbitPlot.
cv::Mat DrawMatchPlot(const TrajectoryRecorder& rec, const FieldGeometry& f,
                      const RobotParams& robot, const BallParams& ball, const std::string& title,
                      std::vector<cv::Rect>* label_boxes = nullptr);

}  // namespace sb::report
