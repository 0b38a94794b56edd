#pragma once
// The simulated VSSS 3 v 3 pitch: a top-down Box2D world (zero gravity) with
// differential-drive robots, a rolling ball and a referee. Box2D stays behind
// a pimpl so vision and controller code never see it.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "common/field.h"
#include "common/types.h"
#include "common/world_state.h"

namespace sb::sim {

/// Referee rules: halves, free ball after a stuck ball.
struct RefereeConfig {
  bool enabled = true;                  ///< false: no goals, kickoffs, free balls or halves
  std::int64_t half_ticks = 150000;     ///< length of a half (2.5 min)
  bool two_halves = true;               ///< false: the match is one half long
  bool switch_sides_at_half = false;    ///< swap the goals the teams defend at half time
  double stuck_speed_mps = 0.05;        ///< ball slower than this counts as stuck
  std::int64_t stuck_ticks = 10000;     ///< stuck this long (10 s) -> free ball
  double free_ball_clearance_m = 0.20;  ///< robots nearer the mark than this are moved away
};

/// Everything constant about a simulation.
struct SimConfig {
  FieldGeometry field;          ///< pitch dimensions
  RobotParams robot;            ///< robot body, motors, wheels
  BallParams ball;              ///< ball size, rolling, bounce
  RefereeConfig referee;        ///< match rules
  double gravity_mps2 = 9.81;   ///< normal load on the wheels (mu * N)
  int velocity_iterations = 3;  ///< Box2D velocity solver iterations per tick
  int position_iterations = 2;  ///< Box2D position solver iterations per tick
  /// Box2D's continuous (bullet) pass runs only on ticks when the ball is faster
  /// than this. Slower, a discrete contact can let the ball sink at most
  /// speed * 1 ms (1.5 mm) into a wall before it is pushed out, and nothing can
  /// tunnel (walls are 2.5 cm thick). 0 = every tick.
  double continuous_above_mps = 1.5;
  /// Throws std::invalid_argument naming the first bad field (e.g. "robot.mass_kg").
  void Validate() const;
};

/// What happened during one Step.
struct StepEvents {
  std::optional<TeamColor> goal_for;  ///< a goal was scored by this team
  bool kickoff = false;               ///< the world was reset to a kickoff placement
  bool free_ball = false;             ///< the ball was stuck and was placed on a free-ball mark
  bool half_time = false;             ///< the first half ended (second half kickoff placed)
  bool full_time = false;             ///< the match clock reached its end (play continues)
};

/// The physics world plus referee. Deterministic: same config, initial
/// state and commands give the same WorldState bit for bit.
class Sim {
 public:
  /// Builds the pitch and places the yellow kickoff (yellow defends left). The model
  /// has no random element, so it takes no seed.
  explicit Sim(const SimConfig& config);
  /// Releases the Box2D world.
  ~Sim();
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;
  /// Moves the world (the moved-from Sim must not be used).
  Sim(Sim&&) noexcept;
  /// Moves the world (the moved-from Sim must not be used).
  Sim& operator=(Sim&&) noexcept;

  /// The state after the last Step (or SetState).
  const WorldState& state() const;
  /// Places robots and ball exactly (poses, velocities, wheel speeds, score,
  /// tick, half, sides) and resets the referee's stuck timer. Throws
  /// std::invalid_argument naming the field on NaN/inf or a body outside the pitch.
  void SetState(const WorldState& s);
  /// Advances one 1 ms tick. Commands are indexed by RobotIndex, saturated to the
  /// top wheel speed; a non-finite command throws std::invalid_argument naming the robot.
  StepEvents Step(const std::array<WheelCommand, kNumRobots>& commands);
  /// Takes robot `index` (RobotIndex) off the pitch for good: its body is disabled and it
  /// is inactive from now on (placements keep it so). The referee's timers are untouched.
  void RemoveRobot(int index);
  /// The configuration this world was built with.
  const SimConfig& config() const;
  /// Ticks the ball has been stuck so far (referee free-ball timer).
  std::int64_t stuck_ticks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// VSSS kickoff placement: ball on the centre spot, the kicking team's attacker
/// just behind it, the other team outside the centre circle; all at rest.
/// tick 0, score 0-0, first half.
WorldState KickoffState(const SimConfig& config, TeamColor kicking_team, bool yellow_defends_left);

/// True when point p lies inside the playable area (field minus corner
/// triangles, plus the goals' insides) with at least margin_m to every wall.
/// A negative margin allows that much penetration.
bool InsidePitch(const FieldGeometry& field, Vec2 p, double margin_m = 0.0);

/// The simulation tick length in seconds (1 ms).
inline constexpr double kTickSeconds = 1e-3;

}  // namespace sb::sim
