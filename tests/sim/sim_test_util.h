#pragma once
// Shared set-ups for the sim tests.

#include <array>

#include "common/field.h"
#include "common/world_state.h"
#include "sim/sim.h"

namespace sb::sim::testing {

/// A config with the referee off (pure physics).
inline SimConfig PhysicsOnly() {
  SimConfig c;
  c.referee.enabled = false;
  return c;
}

/// A world state with every robot off the pitch and the ball at rest at p.
inline WorldState EmptyState(Vec2 ball_pos = {0.0, 0.0}, Vec2 ball_vel = {0.0, 0.0}) {
  WorldState s;
  for (RobotState& r : s.robots) r.active = false;
  s.ball = {ball_pos, ball_vel};
  return s;
}

/// All wheels stopped.
inline std::array<WheelCommand, kNumRobots> Stop() { return {}; }

/// True when every corner of the robot's square lies inside the pitch (tolerance tol_m).
inline bool RobotInside(const FieldGeometry& f, const RobotParams& rp, const Pose2& p,
                        double tol_m) {
  const double h = 0.5 * rp.size_m;
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  for (const double a : {-h, h}) {
    for (const double b : {-h, h}) {
      const Vec2 q{p.x + a * c - b * s, p.y + a * s + b * c};
      if (!InsidePitch(f, q, -tol_m)) return false;
    }
  }
  return true;
}

}  // namespace sb::sim::testing
