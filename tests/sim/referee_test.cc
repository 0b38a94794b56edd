// Referee: goals (whole ball over the line), kickoff, free ball, halves.

#include <gtest/gtest.h>

#include "common/angle.h"
#include "common/rng.h"
#include "sim/sim.h"
#include "tests/sim/sim_test_util.h"

namespace sb::sim {
namespace {

using testing::EmptyState;
using testing::Stop;

struct Tally {
  int goals = 0;
  std::optional<TeamColor> last;
  int kickoffs = 0;
  int free_balls = 0;
};

Tally RunIdle(Sim& sim, int ticks) {
  Tally t;
  for (int k = 0; k < ticks; ++k) {
    const StepEvents ev = sim.Step(Stop());
    if (ev.goal_for) {
      ++t.goals;
      t.last = ev.goal_for;
    }
    t.kickoffs += ev.kickoff ? 1 : 0;
    t.free_balls += ev.free_ball ? 1 : 0;
  }
  return t;
}

struct GoalCase {
  double direction;          // +1 roll right, -1 roll left
  bool yellow_defends_left;  // sides
  TeamColor scorer;          // expected
};

class GoalTest : public ::testing::TestWithParam<GoalCase> {};

TEST_P(GoalTest, BallRolledIntoGoalScoresOnceForTheRightSide) {
  const GoalCase gc = GetParam();
  Sim sim(SimConfig{});
  WorldState s = EmptyState({gc.direction * 0.45, 0.05}, {gc.direction * 1.0, 0.0});
  s.yellow_defends_left = gc.yellow_defends_left;
  sim.SetState(s);
  const Tally t = RunIdle(sim, 3000);
  EXPECT_EQ(t.goals, 1);
  ASSERT_TRUE(t.last.has_value());
  EXPECT_EQ(*t.last, gc.scorer);
  const Score& score = sim.state().score;
  EXPECT_EQ(score.yellow, gc.scorer == TeamColor::kYellow ? 1 : 0);
  EXPECT_EQ(score.blue, gc.scorer == TeamColor::kBlue ? 1 : 0);
  EXPECT_EQ(t.kickoffs, 1);
  // Kickoff placement: ball back on the centre spot, robots stay off.
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0.0, 0.0}));
  for (const RobotState& r : sim.state().robots) EXPECT_FALSE(r.active);
}

INSTANTIATE_TEST_SUITE_P(Sides, GoalTest,
                         ::testing::Values(GoalCase{+1.0, true, TeamColor::kYellow},
                                           GoalCase{-1.0, true, TeamColor::kBlue},
                                           GoalCase{+1.0, false, TeamColor::kBlue},
                                           GoalCase{-1.0, false, TeamColor::kYellow}));

TEST(RefereeTest, PostHitIsNoGoal) {
  const SimConfig c;
  for (const double side : {-1.0, 1.0}) {
    for (const double y_sign : {-1.0, 1.0}) {
      Sim sim(c);
      // Centre line 1 cm outside the post: the ball clips the post and bounces out.
      const double y = y_sign * (c.field.HalfGoal() + 0.01);
      sim.SetState(EmptyState({side * 0.4, y}, {side * 1.5, 0.0}));
      const Tally t = RunIdle(sim, 3000);
      EXPECT_EQ(t.goals, 0) << "side " << side << " y " << y;
      EXPECT_LT(std::abs(sim.state().ball.pos.x), c.field.HalfLength());
    }
  }
}

TEST(RefereeTest, GoalNeedsTheWholeBallOverTheLine) {
  const SimConfig c;
  const double hl = c.field.HalfLength(), r = c.ball.radius_m;
  Sim sim(c);
  sim.SetState(EmptyState({hl + 0.9 * r, 0.0}));  // most of it over, not all
  EXPECT_EQ(RunIdle(sim, 100).goals, 0);
  sim.SetState(EmptyState({hl + r + 0.001, 0.0}));
  EXPECT_EQ(RunIdle(sim, 100).goals, 1);
}

TEST(RefereeTest, KickoffAfterGoalPlacesVsssPositions) {
  const SimConfig c;
  Sim sim(c);
  WorldState s = KickoffState(c, TeamColor::kYellow, true);
  s.ball = {{0.6, 0.05}, {1.5, 0.0}};  // past the blue goalkeeper's reach? it is at y 0
  s.robots[3].pose.y = 0.3;            // move the blue keeper out of the way
  sim.SetState(s);
  StepEvents ev;
  for (int k = 0; k < 1000 && !ev.goal_for; ++k) ev = sim.Step(Stop());
  ASSERT_TRUE(ev.goal_for.has_value());
  EXPECT_EQ(*ev.goal_for, TeamColor::kYellow);
  EXPECT_TRUE(ev.kickoff);
  // Blue conceded, so blue kicks off: blue's attacker is next to the ball.
  WorldState want = KickoffState(c, TeamColor::kBlue, true);
  want.tick = sim.state().tick;
  want.score = {1, 0};
  want.first_kickoff = TeamColor::kYellow;  // the match's first kickoff is remembered
  EXPECT_EQ(sim.state(), want);
  const RobotState& blue_attacker = sim.state().robot({TeamColor::kBlue, 2});
  const RobotState& yellow_attacker = sim.state().robot({TeamColor::kYellow, 2});
  EXPECT_LT(Norm({blue_attacker.pose.x, blue_attacker.pose.y}), 0.1);
  EXPECT_GT(Norm({yellow_attacker.pose.x, yellow_attacker.pose.y}), c.field.center_circle_radius_m);
}

TEST(RefereeTest, KickoffStateKeepsTeamsInTheirHalves) {
  const SimConfig c;
  for (const bool yl : {true, false}) {
    for (const TeamColor kick : {TeamColor::kYellow, TeamColor::kBlue}) {
      const WorldState s = KickoffState(c, kick, yl);
      for (int i = 0; i < kNumRobots; ++i) {
        const int own = -AttackSign(s, RobotAt(i).team);
        EXPECT_GT(own * s.robots[i].pose.x, 0.0) << i;
        EXPECT_TRUE(testing::RobotInside(c.field, c.robot, s.robots[i].pose, 0.0)) << i;
      }
      EXPECT_EQ(s.ball.pos, (Vec2{0.0, 0.0}));
    }
  }
}

TEST(RefereeTest, StuckBallBecomesFreeBallAtNearestMark) {
  SimConfig c;
  Sim sim(c);
  WorldState s = EmptyState({0.1, 0.3});
  // A robot standing on the mark must be moved clear.
  s.robots[4].active = true;
  s.robots[4].pose = {0.40, 0.42, 0.0};
  sim.SetState(s);
  int free_balls = 0;
  std::int64_t at = -1;
  for (int k = 0; k < c.referee.stuck_ticks + 10; ++k) {
    const StepEvents ev = sim.Step(Stop());
    if (ev.free_ball) {
      ++free_balls;
      at = sim.state().tick;
    }
  }
  EXPECT_EQ(free_balls, 1);
  EXPECT_EQ(at, c.referee.stuck_ticks);
  EXPECT_NEAR(sim.state().ball.pos.x, 0.375, 1e-9);
  EXPECT_NEAR(sim.state().ball.pos.y, 0.40, 1e-9);
  const Pose2& p = sim.state().robots[4].pose;
  EXPECT_GE(Norm(Vec2{p.x - 0.375, p.y - 0.40}), c.referee.free_ball_clearance_m - 1e-3);
}

TEST(RefereeTest, PinnedJitteringBallCountsAsStuck) {
  SimConfig c;
  c.referee.stuck_ticks = 3000;
  Sim sim(c);
  // A robot holds the ball against the top wall, pushing into it.
  WorldState s = EmptyState({0.0, c.field.HalfWidth() - c.ball.radius_m});
  s.robots[0].active = true;
  s.robots[0].pose = {0.0, c.field.HalfWidth() - 2 * c.ball.radius_m - 0.04, 0.5 * kPi};
  sim.SetState(s);
  std::array<WheelCommand, kNumRobots> cmd{};
  cmd[0] = {0.6, 0.6};
  bool free_ball = false;
  for (int k = 0; k < 3500 && !free_ball; ++k) free_ball = sim.Step(cmd).free_ball;
  EXPECT_TRUE(free_ball);
}

TEST(RefereeTest, MovingBallIsNotStuck) {
  SimConfig c;
  c.referee.stuck_ticks = 2000;
  Sim sim(c);
  sim.SetState(EmptyState({0.0, -0.3}, {0.0, 0.5}));
  for (int k = 0; k < 1000; ++k) EXPECT_FALSE(sim.Step(Stop()).free_ball);
  EXPECT_LT(sim.stuck_ticks(), 1000);
}

TEST(RefereeTest, HalfTimeSwitchesSidesAndFullTimeIsSignalled) {
  SimConfig c;
  c.referee.half_ticks = 1000;
  c.referee.switch_sides_at_half = true;
  Sim sim(c);
  int half_times = 0, full_times = 0;
  for (int k = 1; k <= 2500; ++k) {
    const StepEvents ev = sim.Step(Stop());
    if (ev.half_time) {
      ++half_times;
      EXPECT_EQ(k, 1000);
      EXPECT_TRUE(ev.kickoff);
      EXPECT_EQ(sim.state().half, 2);
      EXPECT_FALSE(sim.state().yellow_defends_left);
      WorldState want = KickoffState(c, TeamColor::kBlue, false);
      want.tick = 1000;
      want.half = 2;
      want.first_kickoff = TeamColor::kYellow;
      EXPECT_EQ(sim.state(), want);
    }
    if (ev.full_time) {
      ++full_times;
      EXPECT_EQ(k, 2000);
    }
  }
  EXPECT_EQ(half_times, 1);
  EXPECT_EQ(full_times, 1);
}

// The team that did not kick off the first half kicks off the second, whichever it is
// (before the fix the second half always went to blue).
TEST(RefereeTest, SecondHalfKickoffGoesToTheOtherTeam) {
  for (const TeamColor first : {TeamColor::kYellow, TeamColor::kBlue}) {
    SimConfig c;
    c.referee.half_ticks = 500;
    Sim sim(c);
    sim.SetState(KickoffState(c, first, true));
    bool half_time = false;
    for (int k = 1; k <= 500; ++k) half_time = half_time || sim.Step(Stop()).half_time;
    ASSERT_TRUE(half_time);
    WorldState want = KickoffState(c, Opponent(first), true);
    want.tick = 500;
    want.half = 2;
    want.first_kickoff = first;
    EXPECT_EQ(sim.state(), want) << TeamName(first) << " kicked off the first half";
  }
}

TEST(RefereeTest, DisabledRefereeNeverIntervenes) {
  SimConfig c;
  c.referee.enabled = false;
  c.referee.stuck_ticks = 100;
  Sim sim(c);
  sim.SetState(EmptyState({0.8, 0.0}));  // at rest inside the goal
  const Tally t = RunIdle(sim, 2000);
  EXPECT_EQ(t.goals + t.kickoffs + t.free_balls, 0);
  EXPECT_EQ(sim.state().ball.pos, (Vec2{0.8, 0.0}));
}

// Robots moved clear of a free-ball mark, checked against every other robot and
// the walls right after the placement (before Box2D can push anything apart).
void ExpectFreeBallPlacementClear(const Sim& sim, const std::array<bool, kNumRobots>& moved,
                                  const std::string& what) {
  const SimConfig& c = sim.config();
  const WorldState& s = sim.state();
  const double side = c.robot.size_m;
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& r = s.robots[i];
    if (!r.active) continue;
    if (moved[i]) {
      // Inside the field rectangle (not in a goal) and every corner inside the pitch.
      EXPECT_LE(std::abs(r.pose.x), c.field.HalfLength()) << what << " robot " << i;
      EXPECT_TRUE(testing::RobotInside(c.field, c.robot, r.pose, 0.0)) << what << " robot " << i;
    }
    for (int j = 0; j < i; ++j) {
      const RobotState& q = s.robots[j];
      if (!q.active || !(moved[i] || moved[j])) continue;
      // Circumscribed circles apart: no overlap at any heading.
      EXPECT_GE(Norm(Vec2{q.pose.x - r.pose.x, q.pose.y - r.pose.y}), side * std::sqrt(2.0))
          << what << " robots " << j << " and " << i;
    }
  }
}

// Found by the truth soak (match 97, t = 43.155 s): blue 2, 12 cm from the mark,
// was moved out along its bearing onto yellow 2, which stood just outside the
// clearance, leaving their centres 48 mm apart.
TEST(RefereeTest, FreeBallNeverPlacesARobotOnAnother) {
  SimConfig c;
  c.referee.stuck_ticks = 50;
  Sim sim(c);
  WorldState s = EmptyState({-0.30, 0.33});  // nearest mark (-0.375, 0.40)
  s.robots[2].active = true;
  s.robots[2].pose = {-0.5566, 0.4995, 0.66};
  s.robots[5].active = true;
  s.robots[5].pose = {-0.4918, 0.4393, 2.66};
  sim.SetState(s);
  const Tally t = RunIdle(sim, 50);
  ASSERT_EQ(t.free_balls, 1);
  // Outside the clearance: not moved (it settles by some 0.01 mm in 50 ticks).
  EXPECT_NEAR(sim.state().robots[2].pose.x, s.robots[2].pose.x, 1e-4);
  EXPECT_NEAR(sim.state().robots[2].pose.y, s.robots[2].pose.y, 1e-4);
  const Pose2& moved = sim.state().robots[5].pose;
  EXPECT_GE(Norm(Vec2{moved.x + 0.375, moved.y - 0.40}), c.referee.free_ball_clearance_m - 1e-9);
  ExpectFreeBallPlacementClear(sim, {false, false, false, false, false, true}, "soak repro");
}

// Many seeded crowds round each mark, near walls and corners too: every robot
// moved for a free ball lands clear of the others and inside the pitch.
TEST(RefereeTest, FreeBallPlacementIsClearForCrowdsRoundEveryMark) {
  SimConfig c;
  c.referee.stuck_ticks = 5;
  const std::array<Vec2, 4> marks = c.field.FreeBallMarks();
  Rng rng(20261215);
  const double side = c.robot.size_m, clear = c.referee.free_ball_clearance_m;
  int moved_total = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec2 mark = marks[trial % 4];
    WorldState s = EmptyState({mark.x + 0.01, mark.y});
    std::array<bool, kNumRobots> moved{};
    for (int i = 0; i < kNumRobots; ++i) {
      // Rejection-sample a start clear of the others (any heading) and of the walls.
      for (int tries = 0; tries < 200; ++tries) {
        const Pose2 p{mark.x + Uniform(rng, -0.3, 0.3), mark.y + Uniform(rng, -0.3, 0.3),
                      Uniform(rng, -kPi, kPi)};
        if (!InsidePitch(c.field, {p.x, p.y}, side) || std::abs(p.x) > c.field.HalfLength()) {
          continue;
        }
        if (Norm(Vec2{p.x - mark.x - 0.01, p.y - mark.y}) < 0.5 * side * std::sqrt(2.0) + 0.03) {
          continue;
        }
        bool ok = true;
        for (int j = 0; j < i; ++j) {
          const RobotState& q = s.robots[j];
          if (q.active && Norm(Vec2{q.pose.x - p.x, q.pose.y - p.y}) < side * std::sqrt(2.0)) {
            ok = false;
          }
        }
        if (!ok) continue;
        s.robots[i].active = true;
        s.robots[i].pose = p;
        moved[i] = Norm(Vec2{p.x - mark.x, p.y - mark.y}) < clear;
        break;
      }
    }
    Sim sim(c);
    sim.SetState(s);
    bool free_ball = false;
    for (int k = 0; k < 10 && !free_ball; ++k) free_ball = sim.Step(Stop()).free_ball;
    ASSERT_TRUE(free_ball) << "trial " << trial;
    ExpectFreeBallPlacementClear(sim, moved, "trial " + std::to_string(trial));
    for (int i = 0; i < kNumRobots; ++i) moved_total += moved[i] ? 1 : 0;
  }
  EXPECT_GT(moved_total, 400);  // the crowds do make robots move
}

}  // namespace
}  // namespace sb::sim
