// Ball model: constant (Coulomb) rolling deceleration and wall restitution.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim.h"
#include "tests/sim/sim_test_util.h"

namespace sb::sim {
namespace {

using testing::EmptyState;
using testing::PhysicsOnly;
using testing::Stop;

class StoppingTest : public ::testing::TestWithParam<double> {};

TEST_P(StoppingTest, DistanceAndTimeMatchCoulombModel) {
  // A pitch big enough that the ball stops before any wall.
  SimConfig c = PhysicsOnly();
  c.field.length_m = 20.0;
  c.field.width_m = 20.0;
  const double v0 = GetParam();
  const double a = c.ball.rolling_decel_mps2;
  Sim sim(c);
  const Vec2 start{0.0, -8.0};
  sim.SetState(EmptyState(start, {0.0, v0}));
  std::int64_t ticks = 0;
  while (Norm(sim.state().ball.vel) > 0.0 && ticks < 100000) {
    sim.Step(Stop());
    ++ticks;
    // Speed drops linearly (not exponentially as linearDamping would).
    if (ticks == 100) {
      EXPECT_NEAR(sim.state().ball.vel.y, v0 - a * 0.1, 1e-4);
    }
  }
  const double distance = sim.state().ball.pos.y - start.y;
  const double time = TickToSeconds(ticks);
  EXPECT_NEAR(distance, v0 * v0 / (2.0 * a), 0.02 * v0 * v0 / (2.0 * a));
  EXPECT_NEAR(time, v0 / a, 0.02 * v0 / a);
  EXPECT_NEAR(sim.state().ball.pos.x, 0.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Speeds, StoppingTest, ::testing::Values(0.5, 1.0, 2.0));

// Runs the ball into the top wall; returns (velocity just before, just after).
std::pair<Vec2, Vec2> Bounce(const SimConfig& c, Vec2 vel) {
  Sim sim(c);
  sim.SetState(EmptyState({0.0, 0.55}, vel));
  Vec2 before = vel;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 v = sim.state().ball.vel;
    sim.Step(Stop());
    if (sim.state().ball.vel.y < 0.0) return {v, sim.state().ball.vel};
    before = v;
  }
  ADD_FAILURE() << "no bounce";
  return {before, before};
}

TEST(BallTest, WallBounceScalesNormalVelocityByRestitution) {
  const SimConfig c = PhysicsOnly();
  for (const double vy : {0.3, 1.0, 2.5}) {
    const auto [before, after] = Bounce(c, {0.0, vy});
    EXPECT_NEAR(-after.y / before.y, c.ball.wall_restitution, 0.01) << "vy " << vy;
    EXPECT_NEAR(after.x, 0.0, 1e-6);
  }
}

TEST(BallTest, ObliqueBounceKeepsTangentialVelocity) {
  const SimConfig c = PhysicsOnly();
  const auto [before, after] = Bounce(c, {0.6, 1.5});
  EXPECT_NEAR(-after.y / before.y, c.ball.wall_restitution, 0.01);
  EXPECT_NEAR(after.x, before.x, 0.002);  // frictionless ball-wall contact
}

TEST(BallTest, SlowBounceStillBounces) {
  // Box2D's default restitution threshold (1 m/s) would make this stick.
  const SimConfig c = PhysicsOnly();
  const auto [before, after] = Bounce(c, {0.0, 0.6});
  EXPECT_GT(before.y, 0.05);
  EXPECT_NEAR(-after.y / before.y, c.ball.wall_restitution, 0.02);
}

TEST(BallTest, OtherRestitutionIsHonoured) {
  SimConfig c = PhysicsOnly();
  c.ball.wall_restitution = 0.3;
  const auto [before, after] = Bounce(c, {0.0, 1.5});
  EXPECT_NEAR(-after.y / before.y, 0.3, 0.01);
}

TEST(BallTest, BallBouncesOffARobot) {
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  WorldState s = EmptyState({-0.3, 0.0}, {1.0, 0.0});
  s.robots[0].active = true;
  s.robots[0].pose = {0.0, 0.0, 0.0};
  sim.SetState(s);
  for (int k = 0; k < 400; ++k) sim.Step(Stop());
  EXPECT_LT(sim.state().ball.vel.x, 0.0);        // came back
  EXPECT_GT(sim.state().robots[0].pose.x, 0.0);  // and pushed the robot a little
}

}  // namespace
}  // namespace sb::sim
