#pragma once
// Team brain: shooting skill (the paper's steps 1-7), goalkeeper, support/defender and the
// role assignment. It sees only an Observation (estimated, latency-compensated states) and
// returns wheel commands; the motion controller is the only thing that differs between the
// two teams of an experiment.

#include <array>
#include <memory>
#include <vector>

#include "common/field.h"
#include "common/types.h"
#include "controller/motion.h"

namespace sb::controller {

/// A robot as estimated by the predictor.
struct RobotEstimate {
  Pose2 pose;          ///< estimated pose
  Twist twist;         ///< estimated world-frame velocity
  bool valid = false;  ///< false: not seen / not tracked
};

/// The ball as estimated by the predictor.
struct BallEstimate {
  Vec2 pos;            ///< metres
  Vec2 vel;            ///< m/s
  bool valid = false;  ///< false: not seen / not tracked
};

/// What a team's brain sees: estimated, never ground truth.
struct Observation {
  double time_s = 0;                             ///< time the estimates refer to
  TeamColor team = TeamColor::kYellow;           ///< the team this brain plays for
  int attack_sign = +1;                          ///< +1: attacks the +x goal
  std::array<RobotEstimate, kNumRobots> robots;  ///< index RobotIndex
  BallEstimate ball;                             ///< predicted to "now + actuation latency"
  /// Ball positions ahead of `ball`: ball_forecast[k] is at time (k+1)*forecast_dt_s after it.
  std::vector<Vec2> ball_forecast;
  double forecast_dt_s = 0.035;  ///< spacing of ball_forecast
  FieldGeometry field;           ///< the pitch
};

/// What a robot is doing (for overlays and logs).
enum class Phase { kIdle, kApproach, kAlign, kDash, kGoalkeep, kClear, kSupport, kAvoid };

/// Name of a phase, e.g. "approach".
const char* PhaseName(Phase p);

/// A robot's current intent.
struct RobotIntent {
  Phase phase = Phase::kIdle;  ///< skill phase (kAvoid while a back-off or detour is active)
  Pose2 target;                ///< pose handed to the motion controller (or dash heading)
  Vec2 aim;                    ///< shot aim point (attacker), clear direction end (goalie)
};

/// Per-robot skill memory.
struct RobotMemory {
  Phase skill = Phase::kIdle;       ///< phase of the robot's skill (kApproach/kAlign/kDash..)
  double dash_until_s = -1.0;       ///< end of the current dash
  Vec2 dash_aim;                    ///< aim point frozen at the start of the dash
  double cooldown_until_s = -1.0;   ///< no new dash before this time (re-plan first)
  Vec2 stuck_anchor;                ///< position where "barely moving" started
  double stuck_anchor_theta = 0.0;  ///< heading at the anchor
  double stuck_since_s = -1.0;      ///< start of the commanding-but-not-moving interval
  double backoff_until_s = -1.0;    ///< end of a back-off manoeuvre
  WheelCommand last_command;        ///< what was sent last tick
};

/// Team memory between ticks (explicit state, owned by the caller).
struct TeamState {
  std::array<RobotIntent, kRobotsPerTeam> intents;  ///< by robot id
  std::array<RobotMemory, kRobotsPerTeam> memory;   ///< by robot id
  int attacker = -1;                                ///< id of the attacker, -1 = none yet
};

/// Strategy parameters (SI). Both teams use the same values.
struct StrategyConfig {
  RobotParams robot;                    ///< body size (for offsets and clamps)
  BallParams ball;                      ///< ball radius
  double behind_ball_m = 0.075;         ///< shooting point: this far behind the ball centre
  double align_enter_m = 0.045;         ///< approach -> align inside this distance of the point
  double align_exit_m = 0.10;           ///< align -> approach beyond it (hysteresis)
  double dash_angle_deg = 12.0;         ///< heading error to the shot direction allowed to dash
  double dash_lateral_m = 0.02;         ///< distance from the shot line allowed to dash
  double dash_duration_s = 0.35;        ///< "a very short time" (step 7)
  double dash_speed_mps = 1.0;          ///< forward wheel speed during the dash
  double dash_cooldown_s = 0.2;         ///< re-plan time after a dash
  double around_ball_m = 0.12;          ///< lateral clearance when going round the ball
  double approach_speed_mps = 0.5;      ///< nominal speed for the interception time estimate
  double aim_margin_m = 0.05;           ///< aim this far inside the goal post
  double goalie_line_m = 0.045;         ///< goalkeeper line: this far in front of the goal line
  double clear_speed_mps = 0.15;        ///< ball slower than this in the goal area -> clear
  double attacker_hysteresis_m = 0.10;  ///< switch attacker only if this much better placed
  double support_back_m = 0.35;         ///< support stays this far goal-side of the ball
  double avoid_radius_m = 0.20;         ///< potential field: influence radius of other robots
  double avoid_gain = 0.6;              ///< potential field: repulsion weight
  double avoid_lookahead_m = 0.15;      ///< sub-goal distance when detouring
  double contest_radius_m = 0.12;    ///< robots this near the ball are not avoided by the attacker
  double stuck_time_s = 1.0;         ///< commanding but not moving this long -> back off
  double stuck_move_m = 0.02;        ///< "barely moves": less than this from the anchor
  double stuck_turn_deg = 15.0;      ///< ... and turned less than this
  double stuck_command_mps = 0.15;   ///< a command counts as "commanding" above this
  double backoff_s = 0.3;            ///< back-off duration
  double backoff_speed_mps = 0.4;    ///< back-off wheel speed
  double max_wheel_speed_mps = 1.2;  ///< saturation of direct commands (dash, back-off)
  /// Throws std::invalid_argument naming the field on a bad value.
  void Validate() const;
};

/// Shot aim point inside the opposing goal, on the side away from their goalkeeper (the
/// opponent robot nearest their goal centre); the goal centre if none is tracked.
Vec2 ChooseAimPoint(const Observation& obs, const StrategyConfig& config);

/// y where the ball is predicted to cross the goalkeeper's line (from ball_forecast, then
/// straight-line extrapolation of ball.vel); the ball's y if it is not coming towards the
/// goal. Not clamped.
double PredictedCrossingY(const Observation& obs, double line_x);

/// Both teams' brain. Read-only: all memory lives in TeamState.
class TeamStrategy {
 public:
  /// Validates config; motion must not be null (std::invalid_argument).
  TeamStrategy(const StrategyConfig& config, std::shared_ptr<const MotionController> motion);
  /// One control tick: commands for robots 0..2 of obs.team (index = robot id).
  std::array<WheelCommand, kRobotsPerTeam> Update(const Observation& obs, TeamState* state) const;
  /// The configuration.
  const StrategyConfig& config() const { return config_; }

 private:
  StrategyConfig config_;
  std::shared_ptr<const MotionController> motion_;
};

}  // namespace sb::controller
