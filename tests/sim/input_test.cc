// Bad input is rejected with a message naming the field, never propagated.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "sim/sim.h"
#include "tests/sim/sim_test_util.h"

namespace sb::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(InputTest, NonFiniteCommandsAreRejectedNamingTheRobot) {
  Sim sim(SimConfig{});
  const WorldState before = sim.state();
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[4].right_mps = kNaN;
  EXPECT_EQ(ErrorOf([&] { sim.Step(cmd); }), "commands[4] (robot blue 1).right_mps is NaN");
  cmd[4].right_mps = 0.0;
  cmd[0].left_mps = -kInf;
  EXPECT_EQ(ErrorOf([&] { sim.Step(cmd); }), "commands[0] (robot yellow 0).left_mps is infinite");
  EXPECT_EQ(sim.state(), before);  // nothing moved, nothing became NaN
  cmd[0].left_mps = 0.0;
  sim.Step(cmd);
  EXPECT_EQ(sim.state().tick, 1);
}

TEST(InputTest, NonFiniteStateIsRejectedNamingTheField) {
  Sim sim(SimConfig{});
  const WorldState good = sim.state();
  WorldState s = good;
  s.robots[3].pose.x = kNaN;
  EXPECT_EQ(ErrorOf([&] { sim.SetState(s); }), "robots[3].pose.x is NaN");
  s = good;
  s.robots[1].twist.omega = kInf;
  EXPECT_EQ(ErrorOf([&] { sim.SetState(s); }), "robots[1].twist.omega is infinite");
  s = good;
  s.robots[5].wheel.left_mps = kNaN;
  EXPECT_EQ(ErrorOf([&] { sim.SetState(s); }), "robots[5].wheel.left_mps is NaN");
  s = good;
  s.ball.vel.y = -kInf;
  EXPECT_EQ(ErrorOf([&] { sim.SetState(s); }), "ball.vel.y is infinite");
  s = good;
  s.ball.pos.x = kNaN;
  EXPECT_EQ(ErrorOf([&] { sim.SetState(s); }), "ball.pos.x is NaN");
  EXPECT_EQ(sim.state(), good);
}

TEST(InputTest, BodiesOutsideThePitchAreRejected) {
  Sim sim(SimConfig{});
  WorldState s = sim.state();
  s.ball.pos = {0.0, 0.7};
  EXPECT_NE(ErrorOf([&] { sim.SetState(s); }).find("ball.pos"), std::string::npos);
  s = sim.state();
  s.robots[2].pose = {0.74, 0.64, 0.0};  // inside the corner triangle
  EXPECT_NE(ErrorOf([&] { sim.SetState(s); }).find("robots[2].pose"), std::string::npos);
  s.robots[2].active = false;  // off the pitch is fine for an inactive robot
  EXPECT_NO_THROW(sim.SetState(s));
  s.ball.pos = {0.80, 0.0};  // inside the goal is on the pitch
  EXPECT_NO_THROW(sim.SetState(s));
}

TEST(InputTest, WheelSpeedAboveTopSpeedIsRejected) {
  Sim sim(SimConfig{});
  WorldState s = sim.state();
  s.robots[0].wheel.right_mps = 3.0;
  EXPECT_NE(ErrorOf([&] { sim.SetState(s); }).find("robots[0].wheel"), std::string::npos);
}

TEST(InputTest, BadConfigNamesTheField) {
  SimConfig c;
  c.robot.mass_kg = -1.0;
  EXPECT_EQ(ErrorOf([&] { c.Validate(); }), "robot.mass_kg must be > 0 (got -1)");
  EXPECT_EQ(ErrorOf([&] { Sim sim(c); }), "robot.mass_kg must be > 0 (got -1)");
  c = SimConfig{};
  c.ball.rolling_decel_mps2 = kNaN;
  EXPECT_EQ(ErrorOf([&] { c.Validate(); }), "ball.rolling_decel_mps2 is NaN");
  c = SimConfig{};
  c.ball.wall_restitution = 1.5;
  EXPECT_NE(ErrorOf([&] { c.Validate(); }).find("ball.wall_restitution"), std::string::npos);
  c = SimConfig{};
  c.referee.stuck_ticks = 0;
  EXPECT_NE(ErrorOf([&] { c.Validate(); }).find("referee.stuck_ticks"), std::string::npos);
  c = SimConfig{};
  c.field.goal_width_m = 1.3;
  EXPECT_NE(ErrorOf([&] { c.Validate(); }).find("field.goal_width_m"), std::string::npos);
  EXPECT_NO_THROW(SimConfig{}.Validate());
}

TEST(InputTest, InsidePitchGeometry) {
  const FieldGeometry f;
  EXPECT_TRUE(InsidePitch(f, {0.0, 0.0}));
  EXPECT_TRUE(InsidePitch(f, {0.80, 0.1}));     // in the right goal
  EXPECT_TRUE(InsidePitch(f, {-0.84, -0.19}));  // deep in the left goal
  EXPECT_FALSE(InsidePitch(f, {0.80, 0.3}));    // behind the end wall
  EXPECT_FALSE(InsidePitch(f, {0.0, 0.66}));
  EXPECT_FALSE(InsidePitch(f, {0.745, 0.645}));  // corner triangle
  EXPECT_TRUE(InsidePitch(f, {0.0, 0.64}, 0.0));
  EXPECT_FALSE(InsidePitch(f, {0.0, 0.64}, 0.02));
  EXPECT_TRUE(InsidePitch(f, {0.0, 0.655}, -0.01));  // tolerance
}

}  // namespace
}  // namespace sb::sim
