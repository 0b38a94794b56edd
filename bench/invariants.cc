#include "bench/invariants.h"

#include <cmath>
#include <cstdio>

namespace sb::bench {
namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}
bool Finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

InvariantChecker::InvariantChecker(const sim::SimConfig& sim, double tol_m)
    : sim_(sim), tol_m_(tol_m) {}

void InvariantChecker::Violation(double time_s, const std::string& what) {
  ++count_;
  if (violations_.size() >= kMaxKept) return;
  char t[32];
  std::snprintf(t, sizeof t, "t=%.3f s: ", time_s);
  violations_.push_back(t + what);
}

void InvariantChecker::OnFrame(const match::FrameInfo& f) {
  ++frames_;
  const double t = f.time_s;
  const FieldGeometry& field = sim_.field;
  const double half = 0.5 * sim_.robot.size_m, r_ball = sim_.ball.radius_m;
  if (f.truth) {
    const WorldState& s = *f.truth;
    if (!Finite(s.ball.pos) || !Finite(s.ball.vel)) Violation(t, "ball state not finite");
    // A ball or robot may touch a wall: its centre stays its radius (half side) away.
    if (!sim::InsidePitch(field, s.ball.pos, r_ball - tol_m_)) {
      Violation(t, "ball outside the pitch or inside a wall");
    }
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = s.robots[i];
      if (!r.active) continue;
      const std::string name = "robot " + std::to_string(i);
      if (!Finite(r.pose) || !std::isfinite(r.twist.vx) || !std::isfinite(r.twist.vy) ||
          !std::isfinite(r.twist.omega)) {
        Violation(t, name + " state not finite");
        continue;
      }
      if (!sim::InsidePitch(field, {r.pose.x, r.pose.y}, half - tol_m_)) {
        Violation(t, name + " outside the pitch or inside a wall");
      }
      // Squares of side s whose centres are closer than s overlap (their inscribed
      // circles do); the ball overlaps a robot closer than half side + radius.
      for (int j = 0; j < i; ++j) {
        const RobotState& q = s.robots[j];
        const double d = std::hypot(q.pose.x - r.pose.x, q.pose.y - r.pose.y);
        if (q.active && d < sim_.robot.size_m - tol_m_) {
          Violation(t, name + " overlaps robot " + std::to_string(j) + " (centres " +
                           std::to_string(std::lround(d * 1e3)) + " mm apart)");
        }
      }
      if (std::hypot(s.ball.pos.x - r.pose.x, s.ball.pos.y - r.pose.y) < half + r_ball - tol_m_) {
        Violation(t, name + " overlaps the ball");
      }
    }
    const int goals = s.score.yellow + s.score.blue;
    if (goals < last_goals_) Violation(t, "score decreased");
    if (goals > goals_seen_) Violation(t, "score rose without a goal");
    last_goals_ = goals;
  }
  const double vmax = sim_.robot.max_wheel_speed_mps;
  for (int i = 0; i < kNumRobots; ++i) {
    const WheelCommand& c = f.commands[i];
    if (!std::isfinite(c.left_mps) || !std::isfinite(c.right_mps)) {
      Violation(t, "robot " + std::to_string(i) + " wheel command not finite");
    } else if (std::abs(c.left_mps) > vmax + 1e-9 || std::abs(c.right_mps) > vmax + 1e-9) {
      Violation(t, "robot " + std::to_string(i) + " wheel command beyond the limit");
    }
  }
  if (f.ball_measured && !Finite(*f.ball_measured)) Violation(t, "measured ball not finite");
  if (!Finite(f.ball_estimate.pos) || !Finite(f.ball_estimate.vel) || !Finite(f.ball_predicted)) {
    Violation(t, "ball estimate or prediction not finite");
  }
  for (int i = 0; i < kNumRobots; ++i) {
    const auto& a = f.robots_measured[i];
    if (!a) continue;
    if (!Finite(*a)) {
      Violation(t, "measured robot " + std::to_string(i) + " not finite");
      continue;
    }
    // Two ids reported where one robot stands: vision gave one robot two ids.
    for (int j = 0; j < i; ++j) {
      const auto& b = f.robots_measured[j];
      if (b && Finite(*b) && std::hypot(a->x - b->x, a->y - b->y) < 0.5 * sim_.robot.size_m) {
        Violation(t, "vision reports robots " + std::to_string(j) + " and " + std::to_string(i) +
                         " at one place");
      }
    }
  }
}

void InvariantChecker::OnGoal(double time_s, TeamColor /*scorer*/, Vec2 ball) {
  ++goals_seen_;
  const FieldGeometry& field = sim_.field;
  if (!(std::abs(ball.x) > field.HalfLength() && std::abs(ball.y) < field.HalfGoal())) {
    Violation(time_s, "goal counted with the ball at (" + std::to_string(ball.x) + ", " +
                          std::to_string(ball.y) + "), not past a goal line");
  }
}

}  // namespace sb::bench
