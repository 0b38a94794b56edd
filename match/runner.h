#pragma once
// The closed loop one control period at a time, for callers that interleave it
// with something else (the network server): Sense, then optionally hand in an
// external team's commands, then Advance. RunMatch is Sense + Advance in a loop.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "common/types.h"
#include "common/world_state.h"
#include "match/match.h"

namespace sb::match {

/// What the physics did during one period (merged over its 1 ms ticks).
struct PeriodEvents {
  std::optional<TeamColor> goal_for;  ///< a goal was scored by this team
  bool kickoff = false;               ///< kickoff placement (after a goal or at half time)
  bool free_ball = false;             ///< the ball was stuck and placed on a free-ball mark
  bool half_time = false;             ///< the first half ended
};

/// The teams' view at the capture tick: filtered estimates, not the truth. This
/// is what an external team is fed in vision mode.
struct Estimates {
  std::int64_t tick = 0;          ///< capture tick
  bool measured = false;          ///< a frame was processed this period (not dropped)
  std::optional<BallState> ball;  ///< predictor estimate
  bool ball_coasting = false;     ///< the estimate is the model's alone this frame (no measurement)
  std::array<std::optional<RobotState>, kNumRobots> robots{};  ///< filtered pose and twist
};

/// One match, stepped by the caller. Deterministic in (config, seed, the
/// external commands and placements handed in).
class MatchRunner {
 public:
  /// Builds the world, vision stage, filters and controllers. `observer` (optional,
  /// not owned) sees every frame.
  MatchRunner(const MatchConfig& config, std::uint64_t seed, MatchObserver* observer = nullptr);
  ~MatchRunner();
  MatchRunner(const MatchRunner&) = delete;
  MatchRunner& operator=(const MatchRunner&) = delete;

  /// Marks a team as driven from outside: its strategy is not run, and its
  /// robots keep the commands last handed in by SetTeamCommands (zero at first).
  void SetExternal(TeamColor team);
  /// True for a team set external.
  bool external(TeamColor team) const;

  /// True when the match clock has reached its end.
  bool done() const;
  /// The simulated world now.
  const WorldState& world() const;
  /// The match configuration.
  const MatchConfig& config() const;

  /// Measures the world (camera + vision, or noisy truth), updates the filters and
  /// decides the built-in teams' commands for this period, before Advance. Measures
  /// once per period: a further call before Advance does nothing (the world has not
  /// moved), so a caller that holds play still feeds the same estimates. Advance
  /// senses first if nobody did.
  void Sense();
  /// The teams' estimates from this period's Sense.
  const Estimates& estimates() const;
  /// Wheel commands (by robot id 0..2) for an external team, in force from this
  /// period's Sense on. Throws std::logic_error for a team that is not external.
  void SetTeamCommands(TeamColor team, const std::array<WheelCommand, kRobotsPerTeam>& wheels);
  /// Queues this period's commands (after the latency) and runs the physics for
  /// one period. Returns what the referee did.
  PeriodEvents Advance();
  /// Moves the ball and/or robots (a replacement): the filters restart; in a period
  /// already sensed, the bodies are first measured in the next one. Throws
  /// std::invalid_argument (naming the body) for a pose outside the pitch or NaN.
  void Place(const WorldState& placed);

  /// The result so far (call once, at the end).
  MatchResult Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sb::match
