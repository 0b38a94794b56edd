// Shooting skill, goalkeeper and team strategy on plain Observations (no renderer, no sim):
// robots follow the paper's kinematic model (eq. 1); the ball follows a given trajectory.
#include "controller/strategy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/angle.h"

namespace sb::controller {
namespace {

constexpr double kT = 0.035;  // control period

Observation BaseObs() {
  Observation o;
  o.team = TeamColor::kYellow;
  o.attack_sign = +1;
  o.ball.valid = true;
  return o;
}

void SetRobot(Observation* o, TeamColor team, int id, Pose2 p) {
  RobotEstimate& r = o->robots[RobotIndex({team, id})];
  r.pose = p;
  r.valid = true;
}

void SetBall(Observation* o, Vec2 pos, Vec2 vel, int n = 40) {
  o->ball.pos = pos;
  o->ball.vel = vel;
  o->ball_forecast.clear();
  for (int k = 1; k <= n; ++k) o->ball_forecast.push_back(pos + (k * o->forecast_dt_s) * vel);
}

// Moves our robots for one control period on eq. (1) (1 ms steps).
void StepRobots(Observation* o, const std::array<WheelCommand, kRobotsPerTeam>& cmd) {
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    RobotEstimate& r = o->robots[RobotIndex({o->team, id})];
    if (!r.valid) continue;
    const double vl = std::clamp(cmd[id].left_mps, -1.2, 1.2);
    const double vr = std::clamp(cmd[id].right_mps, -1.2, 1.2);
    const double v = 0.5 * (vl + vr), w = (vr - vl) / 0.065;
    for (int s = 0; s < 35; ++s) {
      r.pose.x += v * std::cos(r.pose.theta) * 0.001;
      r.pose.y += v * std::sin(r.pose.theta) * 0.001;
      r.pose.theta = WrapAngle(r.pose.theta + w * 0.001);
    }
    r.twist = {v * std::cos(r.pose.theta), v * std::sin(r.pose.theta), w};
  }
  o->time_s += kT;
}

TeamStrategy MakeStrategy(const std::string& controller) {
  return TeamStrategy(StrategyConfig{},
                      std::shared_ptr<const MotionController>(MakeMotionController(
                          ParseChoice<ControllerKind>(controller, "controller"), MotionLimits{})));
}

class ControllerSkill : public ::testing::TestWithParam<std::string> {};

TEST_P(ControllerSkill, PhasesProgressApproachAlignDashForAStaticBall) {
  const TeamStrategy s = MakeStrategy(GetParam());
  Observation o = BaseObs();
  SetRobot(&o, TeamColor::kYellow, 0, {-0.70, 0.0, kPi / 2});
  SetRobot(&o, TeamColor::kYellow, 1, {-0.30, 0.30, kPi / 2});  // off the line, facing away
  const Vec2 ball{0.10, 0.0};
  SetBall(&o, ball, {0.0, 0.0});
  TeamState st;
  std::vector<Phase> seq;
  bool dashed = false;
  for (int n = 0; n < 400 && !dashed; ++n) {  // 14 s
    const auto cmd = s.Update(o, &st);
    ASSERT_EQ(st.attacker, 1);
    const Phase p = st.intents[1].phase;
    if (seq.empty() || seq.back() != p) seq.push_back(p);
    if (p == Phase::kDash) {
      dashed = true;
      // Step 7 starts behind the ball, on the line to the aim point, facing it.
      const Pose2 r = o.robots[RobotIndex({TeamColor::kYellow, 1})].pose;
      const Vec2 aim = st.intents[1].aim;
      EXPECT_NEAR(aim.x, o.field.HalfLength(), 1e-12);
      const Vec2 u{aim.x - ball.x, aim.y - ball.y};
      const double un = std::hypot(u.x, u.y);
      const double along = ((r.x - ball.x) * u.x + (r.y - ball.y) * u.y) / un;
      const double lateral = std::abs((r.y - ball.y) * u.x - (r.x - ball.x) * u.y) / un;
      EXPECT_LT(along, 0.0);
      EXPECT_LT(lateral, 0.02);
      EXPECT_LT(std::abs(RadToDeg(WrapAngle(std::atan2(u.y, u.x) - r.theta))), 12.0);
      EXPECT_GT(cmd[1].left_mps, 0.5);  // the dash goes forward, fast
      EXPECT_GT(cmd[1].right_mps, 0.5);
    }
    StepRobots(&o, cmd);
  }
  ASSERT_TRUE(dashed) << GetParam() << " never dashed";
  std::string got;
  for (Phase p : seq) got += std::string(PhaseName(p)) + " ";
  std::printf("[ shooting ] %s: %s(dash at t = %.2f s)\n", GetParam().c_str(), got.c_str(),
              o.time_s);
  // approach ... align ... dash, in that order (no avoid: nothing is in the way).
  ASSERT_GE(seq.size(), 3u) << got;
  EXPECT_EQ(seq.front(), Phase::kApproach) << got;
  EXPECT_EQ(seq.back(), Phase::kDash) << got;
  EXPECT_EQ(seq[seq.size() - 2], Phase::kAlign) << got;
  // The dash lasts a short time, then the skill re-plans (approach).
  TeamState after = st;
  for (int n = 0; n < 15; ++n) {
    StepRobots(&o, s.Update(o, &after));
  }
  EXPECT_NE(after.memory[1].skill, Phase::kDash);
}

INSTANTIATE_TEST_SUITE_P(Controller, ControllerSkill,
                         ::testing::Values(std::string("fuzzy"), std::string("proportional")));

TEST(ControllerShooting, GoesRoundTheBallWhenOnTheWrongSide) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetRobot(&o, TeamColor::kYellow, 1, {0.30, 0.01, kPi});  // between ball and their goal
  SetBall(&o, {0.10, 0.0}, {0.0, 0.0});
  TeamState st;
  s.Update(o, &st);
  // The target is beside the ball, not behind it through the ball.
  const Pose2 t = st.intents[1].target;
  EXPECT_EQ(st.intents[1].phase, Phase::kApproach);
  EXPECT_GT(std::abs(t.y - 0.0), 0.1);
}

TEST(ControllerShooting, InterceptsAMovingBallAtTheEarliestReachablePoint) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetRobot(&o, TeamColor::kYellow, 1, {-0.20, -0.30, kPi / 2});
  const Vec2 b{-0.2, 0.3}, v{0.0, -0.5};  // rolling towards the robot's side of the pitch
  SetBall(&o, b, v);
  TeamState st;
  s.Update(o, &st);
  const Pose2 t = st.intents[1].target;
  // The shooting point belongs to a forecast ball position down the ball's path (y < 0.3),
  // not to where the ball is now, and not beyond the last forecast point.
  const double behind = StrategyConfig{}.behind_ball_m;
  double best = 1e9;
  int k_best = -1;
  for (int k = 0; k < static_cast<int>(o.ball_forecast.size()); ++k) {
    const Vec2 bk = o.ball_forecast[k];
    const double ux = 0.75 - bk.x, uy = -bk.y, un = std::hypot(ux, uy);
    const double err = std::hypot(t.x - (bk.x - behind * ux / un), t.y - (bk.y - behind * uy / un));
    if (err < best) {
      best = err;
      k_best = k;
    }
  }
  EXPECT_LT(best, 1e-9);
  EXPECT_GT(k_best, 3);
  // Reachable in time: distance at the nominal approach speed <= the forecast time.
  const Pose2 r = o.robots[RobotIndex({TeamColor::kYellow, 1})].pose;
  EXPECT_LE(std::hypot(t.x - r.x, t.y - r.y) / StrategyConfig{}.approach_speed_mps,
            (k_best + 1) * o.forecast_dt_s + 1e-9);
}

TEST(ControllerShooting, AimPointMovesAwayFromTheGoalkeeper) {
  const StrategyConfig c;
  Observation o = BaseObs();
  SetBall(&o, {0.2, 0.0}, {0.0, 0.0});
  // No opponent: the goal centre.
  Vec2 aim = ChooseAimPoint(o, c);
  EXPECT_NEAR(aim.x, 0.75, 1e-12);
  EXPECT_NEAR(aim.y, 0.0, 1e-12);
  // Their keeper high -> aim low, and vice versa; always inside the mouth.
  SetRobot(&o, TeamColor::kBlue, 0, {0.70, 0.08, kPi / 2});
  SetRobot(&o, TeamColor::kBlue, 1, {0.0, 0.3, 0.0});  // a field player: ignored
  aim = ChooseAimPoint(o, c);
  EXPECT_LT(aim.y, -0.1);
  EXPECT_GT(aim.y, -o.field.HalfGoal());
  SetRobot(&o, TeamColor::kBlue, 0, {0.70, -0.05, kPi / 2});
  aim = ChooseAimPoint(o, c);
  EXPECT_GT(aim.y, 0.1);
  EXPECT_LT(aim.y, o.field.HalfGoal());
  // Attacking the other way.
  o.attack_sign = -1;
  SetRobot(&o, TeamColor::kBlue, 0, {-0.70, 0.1, kPi / 2});
  aim = ChooseAimPoint(o, c);
  EXPECT_NEAR(aim.x, -0.75, 1e-12);
  EXPECT_LT(aim.y, -0.1);
}

TEST(ControllerGoalkeeper, TracksThePredictedCrossingAndStaysInItsArea) {
  for (const std::string name : {"fuzzy", "proportional"}) {
    const TeamStrategy s = MakeStrategy(name);
    Observation o = BaseObs();
    const double line_x = -o.field.HalfLength() + StrategyConfig{}.goalie_line_m;
    SetRobot(&o, TeamColor::kYellow, 0, {line_x, -0.10, kPi / 2});
    const Vec2 b0{0.3, 0.30}, v{-0.6, -0.15};
    const double t_cross = (b0.x - line_x) / -v.x;
    const double y_cross = b0.y + v.y * t_cross;  // 0.0375 m
    TeamState st;
    const double y0_err = std::abs(-0.10 - y_cross);
    double last_err = y0_err;
    for (double t = 0.0; t < t_cross - 0.1; t += kT) {
      SetBall(&o, b0 + t * v, v);
      EXPECT_NEAR(PredictedCrossingY(o, line_x), y_cross, 1e-9);
      const auto cmd = s.Update(o, &st);
      EXPECT_EQ(st.intents[0].phase, Phase::kGoalkeep);
      EXPECT_NEAR(st.intents[0].target.x, line_x, 1e-12);
      EXPECT_NEAR(st.intents[0].target.y, y_cross, 1e-9);
      StepRobots(&o, cmd);
      const Pose2 g = o.robots[RobotIndex({TeamColor::kYellow, 0})].pose;
      EXPECT_LE(std::abs(g.x + o.field.HalfLength()), o.field.goal_area_depth_m) << name;
      EXPECT_LE(std::abs(g.y), 0.5 * o.field.goal_area_width_m) << name;
      last_err = std::abs(g.y - y_cross);
    }
    EXPECT_LT(last_err, 0.5 * y0_err) << name << ": keeper did not move towards the crossing";
  }
  // A shot wide of the goal: the target is clamped to the mouth (+2 cm), still in the area.
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetRobot(&o, TeamColor::kYellow, 0, {-0.70, 0.0, kPi / 2});
  SetBall(&o, {0.0, 0.0}, {-1.0, 0.6});
  TeamState st;
  s.Update(o, &st);
  EXPECT_NEAR(st.intents[0].target.y, o.field.HalfGoal() + 0.02, 1e-12);
}

TEST(ControllerGoalkeeper, ClearsASlowBallInItsArea) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetRobot(&o, TeamColor::kYellow, 0, {-0.70, 0.0, kPi / 2});
  SetBall(&o, {-0.64, 0.10}, {0.02, 0.0});
  TeamState st;
  s.Update(o, &st);
  EXPECT_EQ(st.intents[0].phase, Phase::kClear);
  const Pose2 t = st.intents[0].target;
  EXPECT_LE(std::abs(t.x + o.field.HalfLength()), o.field.goal_area_depth_m + 1e-9);
  EXPECT_GT(std::cos(t.theta), 0.0);  // pushes away from our goal (+x)
}

TEST(ControllerTeam, AttackerHasHysteresisAndSupportKeepsClear) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetBall(&o, {0.0, 0.0}, {0.0, 0.0});
  SetRobot(&o, TeamColor::kYellow, 0, {-0.70, 0.0, kPi / 2});
  SetRobot(&o, TeamColor::kYellow, 1, {-0.30, 0.05, 0.0});
  SetRobot(&o, TeamColor::kYellow, 2, {-0.32, -0.05, 0.0});
  TeamState st;
  s.Update(o, &st);
  EXPECT_EQ(st.attacker, 1);
  EXPECT_EQ(st.memory[2].skill, Phase::kSupport);
  // Robot 2 slightly better placed: no switch (within the hysteresis).
  SetRobot(&o, TeamColor::kYellow, 2, {-0.27, -0.02, 0.0});
  s.Update(o, &st);
  EXPECT_EQ(st.attacker, 1);
  // Much better placed: switch.
  SetRobot(&o, TeamColor::kYellow, 1, {-0.60, 0.40, 0.0});
  s.Update(o, &st);
  EXPECT_EQ(st.attacker, 2);
  // The support's target is off the attacker-ball corridor and goal-side of the ball.
  const Pose2 sup = st.intents[1].target;
  EXPECT_LT(sup.x, 0.0);
  const Pose2 a = o.robots[RobotIndex({TeamColor::kYellow, 2})].pose;
  const Vec2 ab{0.0 - a.x, 0.0 - a.y};
  const double len = std::hypot(ab.x, ab.y);
  const double sp =
      std::clamp(((sup.x - a.x) * ab.x + (sup.y - a.y) * ab.y) / (len * len), 0.0, 1.0);
  EXPECT_GE(std::hypot(sup.x - (a.x + sp * ab.x), sup.y - (a.y + sp * ab.y)), 0.149);
}

TEST(ControllerTeam, PotentialFieldDetoursAroundARobotInTheWay) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetBall(&o, {0.30, 0.0}, {0.0, 0.0});
  SetRobot(&o, TeamColor::kYellow, 1, {-0.30, 0.0, 0.0});
  SetRobot(&o, TeamColor::kBlue, 1, {-0.20, 0.005, kPi});  // 10 cm ahead, on the path
  TeamState st;
  s.Update(o, &st);
  EXPECT_EQ(st.intents[1].phase, Phase::kAvoid);
  EXPECT_GT(std::abs(st.intents[1].target.y), 0.02);  // steers round it
  EXPECT_LT(std::hypot(st.intents[1].target.x + 0.30, st.intents[1].target.y), 0.151);
  // Nothing in the way: no detour.
  o.robots[RobotIndex({TeamColor::kBlue, 1})].valid = false;
  TeamState st2;
  s.Update(o, &st2);
  EXPECT_EQ(st2.intents[1].phase, Phase::kApproach);
}

TEST(ControllerTeam, BacksOffWhenCommandingWithoutMoving) {
  const TeamStrategy s = MakeStrategy("fuzzy");
  Observation o = BaseObs();
  SetBall(&o, {0.30, 0.0}, {0.0, 0.0});
  SetRobot(&o, TeamColor::kYellow, 1, {-0.30, 0.0, 0.0});  // pinned: we never move it
  TeamState st;
  bool backed_off = false;
  for (int n = 0; n < 40 && !backed_off; ++n) {  // 1.4 s
    const auto cmd = s.Update(o, &st);
    if (st.intents[1].phase == Phase::kAvoid) {
      backed_off = true;
      EXPECT_GT(o.time_s, 0.99);
      EXPECT_LT(cmd[1].left_mps, 0.0);  // it was driving forward: back off backwards
      EXPECT_LT(cmd[1].right_mps, 0.0);
    }
    o.time_s += kT;
  }
  EXPECT_TRUE(backed_off);
}

TEST(ControllerTeam, InvalidInputsAreRefused) {
  EXPECT_THROW(TeamStrategy(StrategyConfig{}, nullptr), std::invalid_argument);
  StrategyConfig bad;
  bad.dash_duration_s = std::nan("");
  EXPECT_THROW(TeamStrategy(bad, std::shared_ptr<const MotionController>(
                                     MakeMotionController(ControllerKind::kFuzzy, MotionLimits{}))),
               std::invalid_argument);
  EXPECT_STREQ(PhaseName(Phase::kDash), "dash");
}

}  // namespace
}  // namespace sb::controller
