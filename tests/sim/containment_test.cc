// Nothing ever leaves the pitch: random hard shots and robots driven flat out
// into walls and corners. (Box2D chain shapes collide on one side only; the
// walls here are solid polygons, and this test is the proof.)

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "common/rng.h"
#include "sim/demo.h"
#include "sim/sim.h"
#include "tests/sim/sim_test_util.h"

namespace sb::sim {
namespace {

using testing::EmptyState;
using testing::PhysicsOnly;
using testing::RobotInside;
using testing::Stop;

constexpr double kTol = 0.002;  // allowed contact penetration (m)

void ExpectInside(const Sim& sim, std::int64_t shot) {
  const SimConfig& c = sim.config();
  const WorldState& s = sim.state();
  ASSERT_TRUE(InsidePitch(c.field, s.ball.pos, c.ball.radius_m - kTol))
      << "ball escaped at tick " << s.tick << " (shot " << shot << "): " << s.ball.pos.x << ", "
      << s.ball.pos.y;
  for (int i = 0; i < kNumRobots; ++i) {
    if (!s.robots[i].active) continue;
    ASSERT_TRUE(RobotInside(c.field, c.robot, s.robots[i].pose, kTol))
        << "robot " << i << " escaped at tick " << s.tick << ": " << s.robots[i].pose.x << ", "
        << s.robots[i].pose.y;
  }
}

// The ball is kicked again every 80 ms from wherever it is, in a random
// direction at up to max_speed: it spends most of the run hitting walls,
// corners, posts and the goals' insides.
void RandomShots(const SimConfig& c, int shots, double min_speed, double max_speed,
                 std::uint64_t seed) {
  Sim sim(c);
  Rng rng(Derive(seed, 1));
  WorldState s = EmptyState();
  sim.SetState(s);
  for (int shot = 0; shot < shots; ++shot) {
    s = sim.state();
    const double speed = Uniform(rng, min_speed, max_speed), dir = Uniform(rng, -kPi, kPi);
    s.ball.vel = {speed * std::cos(dir), speed * std::sin(dir)};
    if (shot % 50 == 0) {  // now and then restart from a random spot, even inside a goal
      s.ball.pos = {Uniform(rng, -0.85, 0.85), Uniform(rng, -0.62, 0.62)};
      if (!InsidePitch(c.field, s.ball.pos, c.ball.radius_m)) s.ball.pos = {0.0, 0.0};
    }
    sim.SetState(s);
    for (int k = 0; k < 80; ++k) {
      sim.Step(Stop());
      ExpectInside(sim, shot);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(ContainmentTest, TenThousandRandomShotsStayInside) {
  // Default config: below 1.5 m/s the contacts are discrete (no bullet pass).
  RandomShots(PhysicsOnly(), 10000, 0.0, 4.0, 7);
}

TEST(ContainmentTest, TenThousandRandomShotsStayInsideWithContinuousCollision) {
  SimConfig c = PhysicsOnly();
  c.continuous_above_mps = 0.0;  // bullet pass every tick
  RandomShots(c, 10000, 0.0, 4.0, 8);
}

TEST(ContainmentTest, VeryFastShotsStayInside) {
  // 6-15 m/s: far beyond play speeds.
  RandomShots(PhysicsOnly(), 1000, 6.0, 15.0, 9);
}

TEST(ContainmentTest, RobotsDrivenIntoWallsAndCornersStayInside) {
  const SimConfig c = PhysicsOnly();
  const double vmax = c.robot.max_wheel_speed_mps;
  // Each robot aims at a corner or a goal and drives flat out for 3 s.
  const std::array<Vec2, 6> targets = {
      {{0.9, 0.7}, {-0.9, 0.7}, {0.9, -0.7}, {-0.9, -0.7}, {0.9, 0.0}, {-0.9, 0.0}}};
  for (int round = 0; round < 4; ++round) {
    Sim sim(c);
    WorldState s = EmptyState({0.0, 0.3});
    for (int i = 0; i < kNumRobots; ++i) {
      RobotState& r = s.robots[i];
      r.active = true;
      const double x = -0.3 + 0.3 * (i % 3), y = i < 3 ? -0.15 : 0.15;
      const Vec2 t = targets[(i + round) % 6];
      r.pose = {x, y, std::atan2(t.y - y, t.x - x) + 0.3 * round};
    }
    sim.SetState(s);
    std::array<WheelCommand, kNumRobots> cmd{};
    for (WheelCommand& w : cmd) w = {vmax, vmax};
    for (int k = 0; k < 3000; ++k) {
      sim.Step(cmd);
      ExpectInside(sim, round);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(ContainmentTest, ChaoticPlayStaysInside) {
  // Six robots chasing the ball with random wander, flat-out random spins,
  // ball squeezed against walls: 60 s of it.
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  DemoDriver driver(c, 11, 0.5);
  for (int k = 0; k < 60000; ++k) {
    sim.Step(driver.Commands(sim.state()));
    ExpectInside(sim, k / 1000);
    if (HasFatalFailure()) return;
    if (k % 5000 == 4999) {  // a hard kick now and then
      WorldState s = sim.state();
      s.ball.vel = {4.0 * std::cos(k * 0.7), 4.0 * std::sin(k * 0.7)};
      sim.SetState(s);
    }
  }
}

}  // namespace
}  // namespace sb::sim
