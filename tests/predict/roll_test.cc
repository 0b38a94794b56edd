#include "vision/predict/roll.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/rng.h"
#include "tests/predict/truth.h"

namespace sb::predict {
namespace {

using testing::OneBounce;
using testing::StraightRoll;

const FieldGeometry kField;
const BallParams kBall;

TEST(RollBall, StopDistanceIsVSquaredOverTwoA) {
  const BallState b{{-0.5, 0.1}, {0.8, 0.0}};
  const double d = 0.8 * 0.8 / (2.0 * kBall.rolling_decel_mps2);  // 1.0667 m
  EXPECT_NEAR(StopDistance(0.8, kBall), d, 1e-15);
  const BallState end = RollBall(b, 10.0, kField, kBall);
  EXPECT_NEAR(end.pos.x, -0.5 + d, 1e-12);
  EXPECT_NEAR(end.pos.y, 0.1, 1e-12);
  EXPECT_EQ(end.vel, (Vec2{0.0, 0.0}));
  // On the way: the closed form p0 + u(v0 t - a t²/2), also along a diagonal.
  const BallState diag{{-0.3, -0.2}, {0.4, 0.3}};
  for (double t = 0.0; t < 2.0; t += 0.1) {
    const BallState got = RollBall(diag, t, kField, kBall);
    const BallState want = StraightRoll(diag.pos, diag.vel, kBall.rolling_decel_mps2, t);
    EXPECT_NEAR(got.pos.x, want.pos.x, 1e-12) << t;
    EXPECT_NEAR(got.pos.y, want.pos.y, 1e-12) << t;
    EXPECT_NEAR(got.vel.x, want.vel.x, 1e-12) << t;
    EXPECT_NEAR(got.vel.y, want.vel.y, 1e-12) << t;
  }
}

TEST(RollBall, BallAtRestStaysAndSlowBallClampsToRest) {
  const BallState rest{{0.2, -0.3}, {0.0, 0.0}};
  EXPECT_EQ(RollBall(rest, 5.0, kField, kBall), rest);
  const BallState slow{{0.2, -0.3}, {0.5 * kBall.stop_speed_mps, 0.0}};
  const BallState got = RollBall(slow, 1.0, kField, kBall);
  EXPECT_EQ(got.pos, slow.pos);
  EXPECT_EQ(got.vel, (Vec2{0.0, 0.0}));
  // dt <= 0 and NaN leave the ball as it is.
  const BallState moving{{0.0, 0.0}, {1.0, 0.0}};
  EXPECT_EQ(RollBall(moving, 0.0, kField, kBall), moving);
  EXPECT_EQ(RollBall(moving, std::nan(""), kField, kBall), moving);
}

TEST(RollBall, BounceReversesNormalVelocityTimesRestitution) {
  const Vec2 p0{0.0, 0.3}, v0{0.3, 0.954};
  const double wall_y = kField.HalfWidth() - kBall.radius_m;
  const double a = kBall.rolling_decel_mps2, e = kBall.wall_restitution;
  const BallState b{p0, v0};
  // Just before and just after the contact (analytic contact time).
  const double s = Norm(v0);
  const double l_hit = (wall_y - p0.y) / (v0.y / s);
  const double t_hit = (s - std::sqrt(s * s - 2 * a * l_hit)) / a;
  const BallState before = RollBall(b, t_hit - 1e-9, kField, kBall);
  const BallState after = RollBall(b, t_hit + 1e-9, kField, kBall);
  EXPECT_NEAR(after.vel.y, -e * before.vel.y, 1e-6);
  EXPECT_NEAR(after.vel.x, before.vel.x, 1e-6);
  const RollResult detailed = RollBallDetailed(b, t_hit + 0.1, kField, kBall);
  EXPECT_EQ(detailed.bounces, 1);
  // The whole path matches the hand-solved one-bounce trajectory.
  for (double t = 0.0; t < 1.2; t += 0.05) {
    const BallState got = RollBall(b, t, kField, kBall);
    const BallState want = OneBounce(p0, v0, a, e, wall_y, t);
    EXPECT_NEAR(got.pos.x, want.pos.x, 1e-9) << t;
    EXPECT_NEAR(got.pos.y, want.pos.y, 1e-9) << t;
    EXPECT_NEAR(got.vel.x, want.vel.x, 1e-9) << t;
    EXPECT_NEAR(got.vel.y, want.vel.y, 1e-9) << t;
  }
}

TEST(RollBall, PredictionThroughABounceLandsOnTheRightSide) {
  // Without the wall this ball would be 0.36 m beyond the top wall after 0.5 s.
  const BallState b{{0.1, 0.55}, {0.0, 1.0}};
  const BallState got = RollBall(b, 0.5, kField, kBall);
  const double wall_y = kField.HalfWidth() - kBall.radius_m;
  EXPECT_LT(got.pos.y, wall_y);
  EXPECT_LT(got.vel.y, 0.0);
  EXPECT_NEAR(got.pos.x, 0.1, 1e-12);
  // Analytic: up to the wall, then back at e times the contact speed.
  const BallState want =
      OneBounce(b.pos, b.vel, kBall.rolling_decel_mps2, kBall.wall_restitution, wall_y, 0.5);
  EXPECT_NEAR(got.pos.y, want.pos.y, 1e-9);
}

TEST(RollBall, GoalLineReflectsOutsideTheMouthAndOpensInsideIt) {
  const double hl = kField.HalfLength(), r = kBall.radius_m;
  // Outside the mouth (y = 0.4): bounces off the goal-line wall.
  const BallState wide = RollBall({{0.6, 0.4}, {1.0, 0.0}}, 0.4, kField, kBall);
  EXPECT_LE(wide.pos.x, hl - r + 1e-12);
  EXPECT_LT(wide.vel.x, 0.0);
  // In the mouth: crosses the line, enters the goal, bounces off its back wall.
  const RollResult in = RollBallDetailed({{0.6, 0.0}, {1.0, 0.0}}, 0.3, kField, kBall);
  EXPECT_GT(in.state.pos.x, hl);
  EXPECT_LE(in.state.pos.x, hl + kField.goal_depth_m - r + 1e-12);
  EXPECT_EQ(in.bounces, 1);
  EXPECT_LT(in.state.vel.x, 0.0);
  // Left goal, symmetric.
  const BallState left = RollBall({{-0.6, 0.05}, {-1.0, 0.0}}, 0.2, kField, kBall);
  EXPECT_LT(left.pos.x, -hl);
}

TEST(RollBall, CornerTriangleReflectsAHeadOnBall) {
  // Moving along the diagonal into the top-right 45° corner: head-on to the hypotenuse.
  const double k = 1.0 / std::sqrt(2.0);
  const BallState b{{0.4, 0.3}, {k, k}};
  const RollResult res = RollBallDetailed(b, 0.6, kField, kBall);
  ASSERT_EQ(res.bounces, 1);
  EXPECT_LT(res.state.vel.x, 0.0);
  EXPECT_NEAR(res.state.vel.x, res.state.vel.y, 1e-12);  // straight back
  // The centre never got closer than r to the hypotenuse x + y = hl + hw - c.
  const double limit = kField.HalfLength() + kField.HalfWidth() - kField.corner_m;
  for (double t = 0.0; t < 0.6; t += 0.01) {
    const BallState s = RollBall(b, t, kField, kBall);
    EXPECT_GE((limit - (s.pos.x + s.pos.y)) * k, kBall.radius_m - 1e-9) << t;
  }
}

TEST(RollBall, RandomBallsStayInsideAndNeverSpeedUp) {
  Rng rng(Derive(2026, 5));
  const double hl = kField.HalfLength(), hw = kField.HalfWidth(), r = kBall.radius_m;
  const double corner = (hl + hw - kField.corner_m) / std::sqrt(2.0) - r;
  for (int i = 0; i < 2000; ++i) {
    const BallState b{
        {Uniform(rng, -hl + r + 0.08, hl - r - 0.08), Uniform(rng, -hw + r + 0.08, hw - r - 0.08)},
        {Uniform(rng, -5.0, 5.0), Uniform(rng, -5.0, 5.0)}};
    const double dt = Uniform(rng, 0.0, 4.0);
    const BallState s = RollBall(b, dt, kField, kBall);
    ASSERT_TRUE(std::isfinite(s.pos.x) && std::isfinite(s.pos.y));
    const bool in_goal = std::abs(s.pos.x) > hl - r + 1e-9;
    if (in_goal) {
      EXPECT_LE(std::abs(s.pos.y), kField.HalfGoal() - r + 1e-9) << i;
      EXPECT_LE(std::abs(s.pos.x), hl + kField.goal_depth_m - r + 1e-9) << i;
    } else {
      EXPECT_LE(std::abs(s.pos.y), hw - r + 1e-9) << i;
      EXPECT_LE((std::abs(s.pos.x) + std::abs(s.pos.y)) / std::sqrt(2.0), corner + 1e-9) << i;
    }
    EXPECT_LE(Norm(s.vel), Norm(b.vel) + 1e-12) << i;
    // Rolling is a semigroup: two rolls equal one of the summed duration (up to the
    // stop-speed clamp, v²/2a < 5e-5 m).
    const double t1 = Uniform(rng, 0.0, dt);
    const BallState two = RollBall(RollBall(b, t1, kField, kBall), dt - t1, kField, kBall);
    EXPECT_NEAR(two.pos.x, s.pos.x, 5e-5) << i;
    EXPECT_NEAR(two.pos.y, s.pos.y, 5e-5) << i;
  }
}

TEST(TimeToReachRolling, StraightRollAndBeyondTheStopPoint) {
  const BallState b{{-0.5, 0.0}, {0.8, 0.0}};
  const double a = kBall.rolling_decel_mps2, radius = 0.05;
  // Point 0.5 m ahead: reached when the arc length is 0.45 m: 0.8t - 0.15t² = 0.45.
  const double t = (0.8 - std::sqrt(0.64 - 2 * a * 0.45)) / a;
  EXPECT_NEAR(TimeToReachRolling(b, {0.0, 0.0}, radius, kField, kBall, 15.0), t, 1e-12);
  // Already there, and a point beyond the stop point (1.067 m ahead).
  EXPECT_EQ(TimeToReachRolling(b, b.pos, radius, kField, kBall, 15.0), 0.0);
  EXPECT_TRUE(std::isinf(TimeToReachRolling(b, {0.7, 0.0}, radius, kField, kBall, 15.0)));
  // A point off the line by more than the radius is never reached.
  EXPECT_TRUE(std::isinf(TimeToReachRolling(b, {0.0, 0.2}, radius, kField, kBall, 15.0)));
}

TEST(TimeToReachRolling, ThroughABounce) {
  const Vec2 p0{0.0, 0.3}, v0{0.3, 0.954};
  const double wall_y = kField.HalfWidth() - kBall.radius_m;
  const BallState b{p0, v0};
  // A point on the way back from the top wall.
  const BallState later =
      OneBounce(p0, v0, kBall.rolling_decel_mps2, kBall.wall_restitution, wall_y, 0.9);
  const double t = TimeToReachRolling(b, later.pos, 0.01, kField, kBall, 15.0);
  ASSERT_TRUE(std::isfinite(t));
  EXPECT_LT(t, 0.9);
  const BallState at =
      OneBounce(p0, v0, kBall.rolling_decel_mps2, kBall.wall_restitution, wall_y, t);
  EXPECT_NEAR(Norm(at.pos - later.pos), 0.01, 1e-9);
}

}  // namespace
}  // namespace sb::predict
