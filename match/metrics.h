#pragma once
// Match metrics from ground truth, frame by frame: shots, shots on target,
// time to first shot and possession. Definitions in docs/notes/match.md.

#include <array>
#include <optional>

#include "common/field.h"
#include "common/world_state.h"

namespace sb::match {

/// One team's counters.
struct TeamCounters {
  int shots = 0;                         ///< shots
  int shots_on_target = 0;               ///< shots aimed inside the goal mouth
  std::optional<double> first_shot_s;    ///< time of the first shot
  int possession_frames = 0;             ///< frames this team was nearest the ball
  double last_shot_s = -1e9;             ///< for debouncing dribbles
  bool on_target_since_restart = false;  ///< an on-target shot since the last restart
};

/// Accumulates shots and possession from consecutive ground-truth frames.
class ShotCounter {
 public:
  /// Thresholds (defaults in the notes).
  struct Params {
    double touch_dv_mps = 0.25;        ///< velocity change a touch must cause
    double touch_reach_m = 0.095;      ///< robot centre to ball centre, at most
    double min_shot_speed_mps = 0.3;   ///< slower touches are not shots
    double wide_margin_m = 0.10;       ///< a shot reaches the goal line within goal +- this
    double debounce_s = 0.5;           ///< one shot per team per this interval
    double possession_reach_m = 0.15;  ///< nearest robot within this has possession
  };

  /// Counter for the pitch `f` and ball `b`.
  ShotCounter(const FieldGeometry& f, const BallParams& b);
  /// Same with explicit thresholds.
  ShotCounter(const FieldGeometry& f, const BallParams& b, const Params& p);

  /// Feeds the ground truth at one control frame.
  void OnFrame(const WorldState& w, double time_s);
  /// A goal for `team` (credits a shot on target if none was counted since the restart).
  void OnGoal(TeamColor team, double time_s);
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
  std::array<TeamCounters, 2> teams_{};
  std::optional<BallState> last_;
};

}  // namespace sb::match
