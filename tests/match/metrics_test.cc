#include "match/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"

namespace sb::match {
namespace {

WorldState OneRobot(Vec2 robot, Vec2 ball, Vec2 ball_vel) {
  WorldState w;
  for (auto& r : w.robots) r.active = false;
  w.robots[0].active = true;  // yellow 0, yellow defends left: attacks +x
  w.robots[0].pose = {robot.x, robot.y, 0.0};
  w.ball.pos = ball;
  w.ball.vel = ball_vel;
  return w;
}

TEST(ShotCounterTest, KickTowardsTheGoalMouthIsAShotOnTarget) {
  const FieldGeometry f;
  ShotCounter c(f, BallParams{});
  c.OnFrame(OneRobot({0.40, 0.0}, {0.45, 0.0}, {0.0, 0.0}), 1.0);
  c.OnFrame(OneRobot({0.41, 0.0}, {0.47, 0.0}, {1.2, 0.05}), 1.035);
  EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
  EXPECT_EQ(c.team(TeamColor::kYellow).shots_on_target, 1);
  EXPECT_DOUBLE_EQ(*c.team(TeamColor::kYellow).first_shot_s, 1.035);
  EXPECT_EQ(c.team(TeamColor::kBlue).shots, 0);
  // Dribbling on: no second shot within the debounce time.
  c.OnFrame(OneRobot({0.45, 0.0}, {0.50, 0.0}, {0.6, 0.0}), 1.07);
  EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
}

TEST(ShotCounterTest, AShotIsDefinedByWhereTheBallHeadsNotWhereItEnds) {
  const FieldGeometry f;
  {
    ShotCounter c(f, BallParams{});  // aimed at the wall beside the goal: a shot, not on target
    c.OnFrame(OneRobot({0.40, 0.15}, {0.45, 0.15}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({0.40, 0.15}, {0.46, 0.15}, {1.0, 0.35}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots_on_target, 0);
  }
  {
    // Towards the mouth but too slow to reach the line (v^2/2a = 0.2 m < 0.3 m):
    // a shot, short, so not on target.
    ShotCounter c(f, BallParams{});
    c.OnFrame(OneRobot({0.40, 0.0}, {0.45, 0.0}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({0.40, 0.0}, {0.45, 0.0}, {0.35, 0.0}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots_on_target, 0);
  }
  {
    // A clearance up the far wing from the own half heads for the opponent's line:
    // a shot, nowhere near the mouth.
    ShotCounter c(f, BallParams{});
    c.OnFrame(OneRobot({-0.50, 0.40}, {-0.45, 0.40}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({-0.50, 0.40}, {-0.44, 0.40}, {1.2, 0.3}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots_on_target, 0);
  }
}

TEST(ShotCounterTest, SidewaysSlowBackwardAndUntouchedBallsAreNoShots) {
  const FieldGeometry f;
  auto shots = [&](Vec2 robot, Vec2 ball, Vec2 vel) {
    ShotCounter c(f, BallParams{});
    c.OnFrame(OneRobot(robot, ball, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot(robot, ball, vel), 1.035);
    return c.team(TeamColor::kYellow).shots;
  };
  EXPECT_EQ(shots({0.0, 0.0}, {-0.05, 0.0}, {-1.5, 0.0}), 0);  // towards the own goal
  EXPECT_EQ(shots({0.0, 0.0}, {0.05, 0.0}, {0.2, 1.0}), 0);    // a pass sideways
  EXPECT_EQ(shots({0.0, 0.0}, {0.05, 0.0}, {0.25, 0.0}), 0);   // a nudge, below 0.3 m/s
  EXPECT_EQ(shots({-0.5, 0.0}, {0.45, 0.0}, {1.5, 0.0}), 0);   // no robot near: a bounce
}

TEST(ShotCounterTest, PossessionShares) {
  const FieldGeometry f;
  ShotCounter c(f, BallParams{});
  WorldState w = OneRobot({0.0, 0.0}, {0.1, 0.0}, {0.0, 0.0});
  w.robots[3].active = true;  // blue 0 far from the ball
  w.robots[3].pose = {0.6, 0.3, 0.0};
  for (int i = 0; i < 3; ++i) c.OnFrame(w, 0.035 * i);
  EXPECT_DOUBLE_EQ(c.Possession(TeamColor::kYellow), 1.0);
  EXPECT_DOUBLE_EQ(c.Possession(TeamColor::kBlue), 0.0);
  EXPECT_EQ(c.team(TeamColor::kBlue).shots, 0);
}

TEST(TouchDetectorTest, NeedsAVelocityChangeAndARobotWithinReach) {
  TouchDetector t;
  WorldState w = OneRobot({0.0, 0.0}, {0.06, 0.0}, {0.5, 0.0});
  EXPECT_FALSE(t.OnFrame(w));  // first frame: nothing to compare with
  w.ball.vel = {0.49, 0.0};    // rolling friction only
  EXPECT_FALSE(t.OnFrame(w));
  w.ball.vel = {-0.3, 0.2};  // bounced off the robot
  EXPECT_EQ(t.OnFrame(w), 0);
  t.Reset();
  EXPECT_FALSE(t.OnFrame(w));
}

TEST(RobotPenetrationTest, SeparatingAxisDepthOfTwoSquares) {
  const double s = 0.075;
  EXPECT_NEAR(RobotPenetration({0, 0, 0}, {0.070, 0, 0}, s), 0.005, 1e-12);
  EXPECT_NEAR(RobotPenetration({0, 0, 0}, {0.080, 0, 0}, s), -0.005, 1e-12);
  // Both turned 45 degrees, 10 cm apart along x: their corners overlap by 6 mm along
  // x, but the shallowest way out is along their own edge normal (45 degrees):
  // s - 0.1 cos 45.
  const double q = kPi / 4;
  EXPECT_NEAR(RobotPenetration({0, 0, q}, {0.100, 0, q}, s), s - 0.100 * std::sqrt(0.5), 1e-12);
  // Far apart on a diagonal: clearly separated.
  EXPECT_LT(RobotPenetration({0, 0, 0}, {0.2, 0.2, 0.3}, s), 0.0);
}

}  // namespace
}  // namespace sb::match
