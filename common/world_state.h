#pragma once
// The simulated world as a plain value: copy, compare, hash. Stepping logic
// lives in sim/; this header has no behaviour beyond value semantics.

#include <array>
#include <cstdint>

#include "common/types.h"

namespace sb {

/// One robot's physical state.
struct RobotState {
  Pose2 pose;          ///< centre and heading
  Twist twist;         ///< world-frame velocity
  WheelCommand wheel;  ///< actual wheel speeds after the motor lag (m/s)
  bool active = true;  ///< false: off the pitch (not simulated, not drawn)
  /// Exact equality.
  bool operator==(const RobotState&) const = default;
};

/// The ball's physical state (always on the floor: centre at height radius).
struct BallState {
  Vec2 pos;  ///< centre, metres
  Vec2 vel;  ///< m/s
  /// Exact equality.
  bool operator==(const BallState&) const = default;
};

/// Goals so far, by team colour.
struct Score {
  int yellow = 0;  ///< goals scored by yellow
  int blue = 0;    ///< goals scored by blue
  /// Exact equality.
  bool operator==(const Score&) const = default;
};

/// Everything that defines the world at one tick.
struct WorldState {
  std::int64_t tick = 0;                        ///< 1 ms ticks since the start
  std::array<RobotState, kNumRobots> robots{};  ///< index by RobotIndex()
  BallState ball;                               ///< the ball
  Score score;                                  ///< goals so far
  int half = 1;                                 ///< 1 or 2
  bool yellow_defends_left = true;              ///< which goal yellow defends (x < 0)
  /// Who kicked off the first half; the other team kicks off the second.
  TeamColor first_kickoff = TeamColor::kYellow;

  /// Exact equality of every field.
  bool operator==(const WorldState&) const = default;

  /// Robot by identity.
  const RobotState& robot(RobotId r) const { return robots[RobotIndex(r)]; }
  /// Robot by identity, mutable.
  RobotState& robot(RobotId r) { return robots[RobotIndex(r)]; }
};

/// Simulated time of a tick in seconds.
constexpr double TickToSeconds(std::int64_t tick) { return 1e-3 * static_cast<double>(tick); }

/// 64-bit FNV-1a hash over every field's bit pattern (for determinism tests).
std::uint64_t Hash(const WorldState& s);

/// The goal (sign of x) that a team attacks: +1 right, -1 left.
constexpr int AttackSign(const WorldState& s, TeamColor t) {
  const bool yellow_left = s.yellow_defends_left;
  const bool defends_left = (t == TeamColor::kYellow) == yellow_left;
  return defends_left ? +1 : -1;
}

}  // namespace sb
