// Robot drive model: eq. (1) kinematics, motor lag, traction limits, pushes.

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "sim/sim.h"
#include "tests/sim/sim_test_util.h"

namespace sb::sim {
namespace {

using testing::EmptyState;
using testing::PhysicsOnly;

// No motor lag and (practically) unlimited grip: the ideal kinematic robot.
SimConfig IdealRobot() {
  SimConfig c = PhysicsOnly();
  c.robot.motor_time_constant_s = 0.0;
  c.robot.wheel_friction = 1000.0;
  return c;
}

// One robot (yellow 0) alone at pose p with its wheels already at cmd.
WorldState OneRobot(const Pose2& p, const WheelCommand& wheel = {}) {
  WorldState s = EmptyState({0.0, -0.5});
  RobotState& r = s.robots[0];
  r.active = true;
  r.pose = p;
  r.wheel = wheel;
  return s;
}

// Eq. (1) integrated exactly for constant wheel speeds.
Pose2 Analytic(const Pose2& p0, const WheelCommand& w, double track, double t) {
  const double v = 0.5 * (w.left_mps + w.right_mps);
  const double omega = (w.right_mps - w.left_mps) / track;
  if (std::abs(omega) < 1e-12) {
    return {p0.x + v * t * std::cos(p0.theta), p0.y + v * t * std::sin(p0.theta), p0.theta};
  }
  const double th = p0.theta + omega * t;
  return {p0.x + v / omega * (std::sin(th) - std::sin(p0.theta)),
          p0.y - v / omega * (std::cos(th) - std::cos(p0.theta)), WrapAngle(th)};
}

void ExpectFollowsEq1(const Pose2& p0, const WheelCommand& w) {
  const SimConfig c = IdealRobot();
  Sim sim(c);
  sim.SetState(OneRobot(p0));
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = w;
  double worst = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    sim.Step(cmd);
    const Pose2 want = Analytic(p0, w, c.robot.wheel_track_m, TickToSeconds(k));
    const Pose2& got = sim.state().robots[0].pose;
    worst = std::max(worst, std::hypot(got.x - want.x, got.y - want.y));
    ASSERT_LT(std::abs(WrapAngle(got.theta - want.theta)), 1e-3) << "tick " << k;
  }
  EXPECT_LT(worst, 1e-3) << "worst position error over 1 s (m)";
}

TEST(DriveTest, StraightLineMatchesEq1) { ExpectFollowsEq1({-0.5, 0.1, 0.0}, {1.0, 1.0}); }

TEST(DriveTest, DiagonalStraightLineMatchesEq1) {
  ExpectFollowsEq1({-0.3, -0.3, DegToRad(40.0)}, {0.7, 0.7});
}

TEST(DriveTest, ArcMatchesEq1) { ExpectFollowsEq1({0.0, 0.0, 0.3}, {0.4, 0.6}); }

TEST(DriveTest, TightArcBackwardsMatchesEq1) { ExpectFollowsEq1({0.1, 0.0, -2.0}, {-0.9, -0.2}); }

TEST(DriveTest, TurnOnTheSpotMatchesEq1) { ExpectFollowsEq1({0.2, 0.2, 1.0}, {-0.5, 0.5}); }

TEST(DriveTest, MotorLagIsFirstOrder) {
  SimConfig c = PhysicsOnly();
  c.robot.wheel_friction = 1000.0;  // grip never limits: only the motor lag shows
  const double tau = c.robot.motor_time_constant_s;
  const int tau_ticks = static_cast<int>(std::lround(tau / kTickSeconds));
  Sim sim(c);
  sim.SetState(OneRobot({-0.5, 0.0, 0.0}));
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {1.0, 1.0};
  for (int k = 1; k <= 3 * tau_ticks; ++k) {
    sim.Step(cmd);
    const RobotState& r = sim.state().robots[0];
    const double want = 1.0 - std::exp(-TickToSeconds(k) / tau);
    ASSERT_NEAR(r.wheel.left_mps, want, 1e-9) << "tick " << k;
    ASSERT_NEAR(r.wheel.right_mps, want, 1e-9) << "tick " << k;
    // The body follows its wheels (no slip).
    ASSERT_NEAR(std::hypot(r.twist.vx, r.twist.vy), want, 1e-4) << "tick " << k;
    if (k == tau_ticks) {
      EXPECT_NEAR(r.wheel.left_mps, 1.0 - std::exp(-1.0), 1e-9);  // 63 %
    }
  }
}

TEST(DriveTest, CommandsAreSaturatedAtTopSpeed) {
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  sim.SetState(OneRobot({-0.6, 0.0, 0.0}));
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {50.0, 50.0};
  for (int k = 0; k < 800; ++k) sim.Step(cmd);
  const RobotState& r = sim.state().robots[0];
  EXPECT_LE(r.wheel.left_mps, c.robot.max_wheel_speed_mps);
  EXPECT_NEAR(r.wheel.left_mps, c.robot.max_wheel_speed_mps, 1e-6);
  EXPECT_NEAR(r.twist.vx, c.robot.max_wheel_speed_mps, 1e-3);
}

TEST(DriveTest, TractionLimitsAcceleration) {
  // Default grip (mu = 0.8): the motor wants ~40 m/s^2, friction allows mu * g.
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  sim.SetState(OneRobot({-0.6, 0.0, 0.0}));
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {1.2, 1.2};
  const double a_max = c.robot.wheel_friction * c.gravity_mps2;
  for (int k = 1; k <= 60; ++k) {
    sim.Step(cmd);
    const RobotState& r = sim.state().robots[0];
    ASSERT_LE(r.twist.vx, a_max * TickToSeconds(k) * 1.001 + 1e-6) << "tick " << k;
    if (k == 30) {
      // The wheels spin faster than the body moves: they skid.
      EXPECT_GT(r.wheel.left_mps, r.twist.vx + 0.3);
      EXPECT_NEAR(r.twist.vx, a_max * 0.030, 0.01);
    }
  }
}

TEST(DriveTest, PushedRobotSkidsSideways) {
  // Yellow 0 drives flat out into the side of blue 0, which holds its wheels
  // at zero. Pushes are forces through Box2D contacts, so blue 0 must slide.
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  WorldState s = EmptyState({0.0, -0.5});
  RobotState& pusher = s.robots[0];
  pusher.active = true;
  pusher.pose = {-0.20, 0.0, 0.0};
  RobotState& victim = s.robots[3];
  victim.active = true;
  victim.pose = {0.0, 0.0, 0.5 * kPi};  // broadside to the pusher
  sim.SetState(s);
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {1.2, 1.2};
  for (int k = 0; k < 1000; ++k) sim.Step(cmd);
  const RobotState& v = sim.state().robots[3];
  EXPECT_GT(v.pose.x, 0.02) << "the stalled robot was not displaced";
  EXPECT_EQ(v.wheel.left_mps, 0.0);  // its wheels never turned: it skidded
  EXPECT_EQ(v.wheel.right_mps, 0.0);
  EXPECT_GT(sim.state().robots[0].pose.x, -0.20 + 0.1);
}

TEST(DriveTest, HeadOnPushMovesAStalledRobot) {
  const SimConfig c = PhysicsOnly();
  Sim sim(c);
  WorldState s = EmptyState({0.0, -0.5});
  s.robots[0].active = true;
  s.robots[0].pose = {-0.25, 0.0, 0.0};
  s.robots[3].active = true;
  s.robots[3].pose = {0.0, 0.0, kPi};  // facing the pusher
  sim.SetState(s);
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {1.2, 1.2};
  for (int k = 0; k < 1000; ++k) sim.Step(cmd);
  EXPECT_GT(sim.state().robots[3].pose.x, 0.02);
}

}  // namespace
}  // namespace sb::sim
