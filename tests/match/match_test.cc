#include "match/match.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/record.h"
#include "report/trajectory.h"

namespace sb::match {
namespace {

MatchOptions Truth(double duration_s) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = duration_s;
  o.two_halves = false;
  return o;
}

TEST(MatchConfigTest, OptionsReachEveryModule) {
  MatchOptions o = Truth(60);
  o.two_halves = true;
  o.stuck_s = 3.0;
  o.camera.noise_sigma = 7.0;
  o.camera.tilt_deg = 4.0;
  o.period_ms = 40;
  const MatchConfig c = BuildMatchConfig(o);
  EXPECT_EQ(c.sim.referee.half_ticks, 30000);
  EXPECT_EQ(c.sim.referee.stuck_ticks, 3000);
  EXPECT_DOUBLE_EQ(c.camera.imperfections.noise_sigma, 7.0);
  EXPECT_DOUBLE_EQ(c.camera.model.tilt_deg, 4.0);
  EXPECT_DOUBLE_EQ(c.vision.period_s, 0.040);
  o.latency_ms = -1;
  EXPECT_THROW(BuildMatchConfig(o), std::invalid_argument);
}

TEST(MatchConfigTest, PlacementLeavesUnlistedRobotsOff) {
  MatchOptions o = Truth(1);
  o.initial.explicit_robots = true;
  RobotSetup r;
  r.id = {TeamColor::kBlue, 2};
  r.pose = {0.2, -0.1, 1.0};
  o.initial.robots.push_back(r);
  o.initial.ball = BallState{{0.1, 0.2}, {0.3, 0.0}};
  const WorldState w = InitialWorld(BuildMatchConfig(o));
  for (int i = 0; i < kNumRobots; ++i) EXPECT_EQ(w.robots[i].active, i == 5) << i;
  EXPECT_EQ(w.robots[5].pose, r.pose);
  EXPECT_EQ(w.ball.vel.x, 0.3);
}

TEST(MatchLoopTest, SameSeedSameMatchDifferentSeedDifferent) {
  const MatchConfig c = BuildMatchConfig(Truth(8));
  const MatchResult a = RunMatch(c, 7), b = RunMatch(c, 7), d = RunMatch(c, 8);
  EXPECT_EQ(io::ToJson({{}, a}, false).dump(), io::ToJson({{}, b}, false).dump());
  EXPECT_EQ(a.final_hash, b.final_hash);
  EXPECT_NE(a.final_hash, d.final_hash);
  // 8 s at T = 35 ms: frames at 0, 35, ..., 7980 ms.
  EXPECT_EQ(a.frames, 229);
}

// First frame at which the truth pose of robot `i` has moved.
class MoveWatcher : public MatchObserver {
 public:
  void OnFrame(const FrameInfo& f) override {
    const Pose2& p = f.truth->robots[1].pose;
    if (!first_ && (std::fabs(p.x) > 1e-4 || std::fabs(p.theta) > 1e-3)) first_ = f.tick;
    ++frames_;
  }
  std::optional<std::int64_t> first_;
  int frames_ = 0;
};

TEST(MatchLoopTest, ActuationLatencyDelaysTheFirstMovement) {
  std::array<std::int64_t, 2> first{};
  const int latency[2] = {0, 105};
  for (int k = 0; k < 2; ++k) {
    MatchOptions o = Truth(1.0);
    o.referee = false;
    o.latency_ms = latency[k];
    o.initial.explicit_robots = true;
    RobotSetup r;
    r.id = {TeamColor::kYellow, 1};
    r.goto_target = Pose2{0.3, 0.0, 0.0};
    o.initial.robots.push_back(r);
    MoveWatcher w;
    RunMatch(BuildMatchConfig(o), 1, &w);
    ASSERT_TRUE(w.first_.has_value());
    first[k] = *w.first_;
    EXPECT_EQ(w.frames_, 29);
  }
  // Zero latency: the command of frame 0 acts at once, so the robot has moved by frame 1.
  EXPECT_EQ(first[0], 35);
  // 105 ms = 3 frames later.
  EXPECT_EQ(first[1], 35 + 105);
}

TEST(MatchLoopTest, GoalIsCountedForTheRightTeamAndPlayRestarts) {
  MatchOptions o = Truth(3.0);
  o.initial.explicit_robots = true;
  o.initial.ball = BallState{{0.45, 0.0}, {1.5, 0.0}};  // into the right goal: yellow's
  report::TrajectoryRecorder rec;
  const MatchResult r = RunMatch(BuildMatchConfig(o), 3, &rec);
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_EQ(r.goals[0].scorer, TeamColor::kYellow);
  EXPECT_GT(r.goals[0].ball.x, 0.7);
  EXPECT_LT(r.goals[0].time_s, 1.0);
  EXPECT_EQ(r.home.goals, 1);
  EXPECT_EQ(r.away.goals, 0);
  EXPECT_EQ(r.kickoffs, 1);
  // No robot touched the ball: a goal, but no shot (shots are touches).
  EXPECT_EQ(r.home.shots, 0);
  EXPECT_EQ(r.home.shots_on_target, 0);
  ASSERT_EQ(rec.breaks().size(), 1u);
  ASSERT_EQ(rec.goals().size(), 1u);
}

// The predictor is scored at every latency, including those below half a period
// (before the fix latency < 17 ms gave n = 0 and an rmse of 0).
TEST(MatchLoopTest, PredictorErrorIsMeasuredAtEveryLatency) {
  for (const int latency : {0, 10, 17, 35, 70, 140}) {
    MatchOptions o = Truth(6.0);
    o.latency_ms = latency;
    const MatchResult r = RunMatch(BuildMatchConfig(o), 4);
    EXPECT_GT(r.predictor_mm.n, 100) << latency;
    EXPECT_GT(r.predictor_mm.rmse, 0.0) << latency;
    // With 1 mm measurement noise the estimate at the capture tick is within a few mm.
    if (latency == 0) {
      EXPECT_LT(r.predictor_mm.p95, 10.0);
    }
  }
}

TEST(MatchLoopTest, EachHalfIsKickedOffByTheOtherTeam) {
  for (const TeamColor first : {TeamColor::kYellow, TeamColor::kBlue}) {
    MatchOptions o = Truth(4.0);
    o.two_halves = true;
    o.initial.kicking_team = first;
    const MatchResult r = RunMatch(BuildMatchConfig(o), 2);
    EXPECT_EQ(r.half_kickoffs, (std::vector<TeamColor>{first, Opponent(first)}));
  }
  EXPECT_EQ(RunMatch(BuildMatchConfig(Truth(1.0)), 2).half_kickoffs.size(), 1u);
}

TEST(MatchLoopTest, RuleStatsGiveEachFuzzyRulesShareOfTheActivation) {
  MatchOptions o = Truth(30.0);
  MatchConfig c = BuildMatchConfig(o);
  EXPECT_TRUE(RunMatch(c, 3).rule_stats[0].empty());  // only when asked for
  c.collect_rule_stats = true;
  const MatchResult r = RunMatch(c, 3);
  ASSERT_EQ(r.rule_stats[0].size(), 26u);  // yellow: fuzzy
  EXPECT_TRUE(r.rule_stats[1].empty());    // blue: proportional, no rules
  double sum = 0.0;
  int fired = 0;
  for (const auto& s : r.rule_stats[0]) {
    sum += s.activation_share;
    fired += s.activation_share > 0 ? 1 : 0;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_GE(fired, 20);  // 30 s of play: nearly every rule (a 5-minute match: all 26)
  EXPECT_EQ(r.rule_stats[0][0].rule.rfind("if distance is Near", 0), 0u);
  const io::json j = io::ToJson({{}, r});
  ASSERT_TRUE(j.contains("rule_stats"));
  EXPECT_EQ(j["rule_stats"]["yellow"].size(), 26u);
  EXPECT_FALSE(j["rule_stats"].contains("blue"));
}

TEST(MatchLoopTest, TruthModeNoiseShowsInTheMeasurementError) {
  MatchOptions o = Truth(2.0);
  o.truth_noise.pos_sigma_m = 0.003;
  const MatchResult r = RunMatch(BuildMatchConfig(o), 5);
  // |2-D Gaussian| with sigma 3 mm per axis: RMS = 3 sqrt(2) = 4.24 mm.
  EXPECT_NEAR(r.vision.ball_mm.rmse, 4.24, 0.8);
  EXPECT_NEAR(r.vision.robot_mm.rmse, 4.24, 0.5);
  EXPECT_EQ(r.vision.ball_found_rate, 1.0);
}

#if SB_WITH_OSMESA
TEST(MatchLoopTest, VisionModeMeasuresAgainstTruthAndIsDeterministic) {
  MatchOptions o;
  o.mode = Mode::kVision;
  o.duration_s = 1.5;
  o.two_halves = false;
  const MatchConfig c = BuildMatchConfig(o);
  const MatchResult a = RunMatch(c, 9);
  const MatchResult b = RunMatch(c, 9);
  EXPECT_EQ(io::ToJson({{}, a}, false).dump(), io::ToJson({{}, b}, false).dump());
  EXPECT_EQ(a.frames, 43);
  EXPECT_GT(a.vision.ball_found_rate, 0.97);
  EXPECT_LT(a.vision.ball_mm.p95, 6.0);
  EXPECT_LT(a.vision.robot_mm.p95, 6.0);
  EXPECT_LT(a.vision.heading_deg.p95, 4.0);
  EXPECT_EQ(a.vision.robot_mm.n, 43 * 6);
}
#endif

}  // namespace
}  // namespace sb::match
