#include "bench/invariants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::bench {
namespace {

// A legal frame: robots spread out, ball at the centre spot, all at rest.
struct Frame {
  WorldState w;
  match::FrameInfo info;
  Frame() {
    for (int i = 0; i < kNumRobots; ++i) {
      w.robots[i].pose = {-0.5 + 0.2 * i, 0.3, 0.0};
      w.robots[i].active = true;
    }
    w.ball.pos = {0.0, 0.0};
    info.truth = &w;
    info.time_s = 1.0;
  }
};

long Violations(Frame& f, const sim::SimConfig& sim = {}) {
  InvariantChecker c(sim);
  c.OnFrame(f.info);
  return c.count();
}

TEST(InvariantCheckerTest, ALegalFrameHasNoViolation) {
  Frame f;
  EXPECT_EQ(Violations(f), 0);
}

TEST(InvariantCheckerTest, EachBrokenInvariantIsFound) {
  const sim::SimConfig sim;
  {
    Frame f;
    f.w.ball.vel.x = std::nan("");
    EXPECT_EQ(Violations(f), 1) << "non-finite ball";
  }
  {
    Frame f;
    f.w.robots[2].pose.x = 0.74;  // 1 cm from the right wall: half a robot inside it
    f.w.robots[2].pose.y = 0.5;
    EXPECT_GE(Violations(f), 1) << "robot in a wall";
  }
  {
    Frame f;
    f.w.robots[1].pose = {f.w.robots[0].pose.x + 0.06, 0.3, 0.0};  // 6 cm apart: overlap
    EXPECT_EQ(Violations(f), 1) << "overlap";
  }
  {
    Frame f;  // touching face to face (7.5 cm) is allowed
    f.w.robots[1].pose = {f.w.robots[0].pose.x + sim.robot.size_m, 0.3, 0.0};
    EXPECT_EQ(Violations(f), 0);
  }
  {
    Frame f;
    f.info.commands[3].left_mps = sim.robot.max_wheel_speed_mps * 1.01;
    EXPECT_EQ(Violations(f), 1) << "wheel beyond its limit";
  }
  {
    Frame f;  // two ids at one place: vision gave one robot two ids
    f.info.robots_measured[0] = Pose2{0.1, 0.1, 0};
    f.info.robots_measured[4] = Pose2{0.11, 0.1, 0};
    EXPECT_EQ(Violations(f), 1) << "duplicate id";
  }
}

TEST(InvariantCheckerTest, GoalsNeedTheBallPastTheLineAndTheScoreOnlyRisesWithThem) {
  Frame f;
  InvariantChecker c{sim::SimConfig{}};
  c.OnFrame(f.info);
  c.OnGoal(2.0, TeamColor::kYellow, {0.80, 0.05});  // in the right goal
  f.w.score.yellow = 1;
  c.OnFrame(f.info);
  EXPECT_EQ(c.count(), 0);
  f.w.score.blue = 1;  // a second goal nobody reported
  c.OnFrame(f.info);
  EXPECT_EQ(c.count(), 1);
  c.OnGoal(3.0, TeamColor::kBlue, {0.5, 0.0});  // reported, but the ball is on the pitch
  EXPECT_EQ(c.count(), 2);
  f.w.score = {};
  c.OnFrame(f.info);  // the score went back down
  EXPECT_EQ(c.count(), 3);
  EXPECT_EQ(c.violations().size(), 3u);
}

}  // namespace
}  // namespace sb::bench
