#include "match/metrics.h"

#include <gtest/gtest.h>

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

TEST(ShotCounterTest, WideSlowAndBackwardTouchesAreNotOnTarget) {
  const FieldGeometry f;
  {
    ShotCounter c(f, BallParams{});  // aimed at the wall beside the goal: a shot, not on target
    c.OnFrame(OneRobot({0.40, 0.15}, {0.45, 0.15}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({0.40, 0.15}, {0.46, 0.15}, {1.0, 0.35}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 1);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots_on_target, 0);
  }
  {
    ShotCounter c(f, BallParams{});  // too slow to reach the line: v^2/(2a) = 0.15 m < 0.3 m
    c.OnFrame(OneRobot({0.40, 0.0}, {0.45, 0.0}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({0.40, 0.0}, {0.45, 0.0}, {0.3, 0.0}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 0);
  }
  {
    ShotCounter c(f, BallParams{});  // towards the own goal
    c.OnFrame(OneRobot({0.0, 0.0}, {-0.05, 0.0}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({0.0, 0.0}, {-0.06, 0.0}, {-1.5, 0.0}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 0);
  }
  {
    ShotCounter c(f, BallParams{});  // no robot near: a wall bounce, not a touch
    c.OnFrame(OneRobot({-0.5, 0.0}, {0.45, 0.0}, {0.0, 0.0}), 1.0);
    c.OnFrame(OneRobot({-0.5, 0.0}, {0.45, 0.0}, {1.5, 0.0}), 1.035);
    EXPECT_EQ(c.team(TeamColor::kYellow).shots, 0);
  }
}

TEST(ShotCounterTest, GoalWithoutCountedShotIsCreditedAndPossessionShares) {
  const FieldGeometry f;
  ShotCounter c(f, BallParams{});
  WorldState w = OneRobot({0.0, 0.0}, {0.1, 0.0}, {0.0, 0.0});
  w.robots[3].active = true;  // blue 0 far from the ball
  w.robots[3].pose = {0.6, 0.3, 0.0};
  for (int i = 0; i < 3; ++i) c.OnFrame(w, 0.035 * i);
  EXPECT_DOUBLE_EQ(c.Possession(TeamColor::kYellow), 1.0);
  EXPECT_DOUBLE_EQ(c.Possession(TeamColor::kBlue), 0.0);
  c.OnGoal(TeamColor::kBlue, 2.0);
  EXPECT_EQ(c.team(TeamColor::kBlue).shots, 1);
  EXPECT_EQ(c.team(TeamColor::kBlue).shots_on_target, 1);
  EXPECT_DOUBLE_EQ(*c.team(TeamColor::kBlue).first_shot_s, 2.0);
}

}  // namespace
}  // namespace sb::match
