#pragma once
// Deterministic ball rolling model: constant rolling deceleration until the
// ball stops, reflection off the side walls, the goal-line walls (not in the
// goal mouth: the ball enters the goal there), the inside of the goals and the
// 45° corner triangles, with the wall restitution on the normal component.
// Both ball predictors use it to roll their estimate forward.

#include <Eigen/Core>

#include "common/field.h"
#include "common/types.h"
#include "common/world_state.h"

namespace sb::predict {

/// The outcome of rolling a ball forward, with what the Kalman filter needs.
struct RollResult {
  BallState state;       ///< ball after dt
  int bounces = 0;       ///< wall contacts on the way
  bool stopped = false;  ///< true if the ball came to rest within dt
  /// Linear map the bounces applied to the velocity (product of I - (1+e)·n·nᵀ);
  /// identity when there was no bounce. Used as the bounce Jacobian.
  Eigen::Matrix2d velocity_map = Eigen::Matrix2d::Identity();
};

/// Rolls b forward by dt_s (dt_s <= 0 or NaN: unchanged), with walls and restitution.
RollResult RollBallDetailed(const BallState& b, double dt_s, const FieldGeometry& f,
                            const BallParams& p);

/// Rolls b forward by dt_s: decelerates at p.rolling_decel_mps2 until rest, bounces off walls.
BallState RollBall(const BallState& b, double dt_s, const FieldGeometry& f, const BallParams& p);

/// Seconds until the rolling ball's centre is within radius_m of point (0 if it already is);
/// +inf if it never gets there within max_horizon_s.
double TimeToReachRolling(const BallState& b, Vec2 point, double radius_m, const FieldGeometry& f,
                          const BallParams& p, double max_horizon_s);

/// Distance a ball rolls before it stops on an open floor: v²/(2a) (+inf if a <= 0).
double StopDistance(double speed_mps, const BallParams& p);

}  // namespace sb::predict
