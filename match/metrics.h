#pragma once
// Match metrics from ground truth, frame by frame: touches, shots, shots on
// target, time to first shot, possession, and the robot-overlap geometry the
// scenario invariants use. Definitions in docs/notes/match.md.

#include <array>
#include <optional>

#include "common/field.h"
#include "common/world_state.h"

namespace sb::match {

/// Detects touches: between two consecutive frames the ball's velocity changed by
/// more than rolling friction explains (~0.01 m/s per 35 ms frame) while a robot
/// was within reach. The one definition of a touch for metrics and scenarios.
class TouchDetector {
 public:
  /// Thresholds.
  struct Params {
    double dv_mps = 0.2;     ///< velocity change a touch must cause
    double reach_m = 0.095;  ///< robot centre to ball centre, at most
  };
  /// Detector with default thresholds.
  TouchDetector() = default;
  /// Detector with explicit thresholds.
  explicit TouchDetector(const Params& p) : p_(p) {}
  /// Feeds one frame; returns the RobotIndex of the toucher (the nearest robot).
  std::optional<int> OnFrame(const WorldState& w);
  /// Forgets the previous frame (after a placement).
  void Reset() { last_.reset(); }

 private:
  Params p_;
  std::optional<BallState> last_;
};

/// One team's counters.
struct TeamCounters {
  int shots = 0;                       ///< touches sending the ball towards the opponent's line
  int shots_on_target = 0;             ///< of which rolling straight into the goal mouth
  std::optional<double> first_shot_s;  ///< time of the first shot
  int possession_frames = 0;           ///< frames this team was nearest the ball
  double last_shot_s = -1e9;           ///< for debouncing dribbles
};

/// Accumulates shots and possession from consecutive ground-truth frames.
///
/// A shot is a touch after which the ball moves towards the opponent's goal line
/// at >= min_shot_speed_mps (velocity component along the attack direction), at
/// most one per team per debounce_s. Where it ends plays no part. A shot is on
/// target when its straight decelerating roll (no bounces, no robots) would cross
/// the goal line inside the mouth. Goals are counted by the referee, apart from shots.
class ShotCounter {
 public:
  /// Thresholds (defaults in the notes).
  struct Params {
    TouchDetector::Params touch;       ///< what a touch is
    double min_shot_speed_mps = 0.3;   ///< ball speed towards the opponent's line, at least
    double debounce_s = 0.5;           ///< one shot per team per this interval
    double possession_reach_m = 0.15;  ///< nearest robot within this has possession
  };

  /// Counter for the pitch `f` and ball `b`.
  ShotCounter(const FieldGeometry& f, const BallParams& b);
  /// Same with explicit thresholds.
  ShotCounter(const FieldGeometry& f, const BallParams& b, const Params& p);

  /// Feeds the ground truth at one control frame.
  void OnFrame(const WorldState& w, double time_s);
  /// Placement after a goal or a free ball: forget the previous ball state.
  void OnRestart();

  /// Counters of a team.
  const TeamCounters& team(TeamColor t) const { return teams_[static_cast<int>(t)]; }
  /// Possession share of a team (0 when nobody ever had the ball).
  double Possession(TeamColor t) const;

 private:
  void CountShot(TeamColor team, const WorldState& w, double time_s);

  FieldGeometry field_;
  BallParams ball_;
  Params p_;
  TouchDetector touch_;
  std::array<TeamCounters, 2> teams_{};
};

/// How far two square robots of side `size_m` interpenetrate (separating-axis
/// test over both squares' axes): > 0 overlap depth in metres, <= 0 the gap along
/// the best separating axis.
double RobotPenetration(const Pose2& a, const Pose2& b, double size_m);

}  // namespace sb::match
