// MatchRunner, the loop one period at a time: an external team handed the built-in team's
// commands plays RunMatch's match, an external team moves only by the commands handed in,
// and placements land.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "match/match.h"
#include "match/runner.h"

namespace sb::match {
namespace {

MatchConfig Short(double s) {
  MatchOptions o;
  o.duration_s = s;
  o.mode = Mode::kTruth;
  return BuildMatchConfig(o);
}

// Each frame RunMatch shows its observer: the capture tick, the world then, the commands.
struct FrameLog : MatchObserver {
  struct Frame {
    std::int64_t tick = 0;
    std::uint64_t world = 0;
    std::array<WheelCommand, kNumRobots> commands{};
  };
  std::vector<Frame> frames;
  void OnFrame(const FrameInfo& f) override {
    frames.push_back({f.tick, Hash(*f.truth), f.commands});
  }
};

// The truth is not the loop RunMatch is made of: a runner whose yellow team is external,
// driven by a test-side team that hands in each period the commands RunMatch's built-in
// yellow team issued in that period. Yellow's strategy never runs here, so a shift between
// when the built-in commands act and when handed-in ones do, a period sensing another world
// than the one it advances, or a loop that skips or repeats a step, plays another match.
TEST(RunnerTest, AnExternalTeamSendingTheBuiltInCommandsPlaysRunMatchsMatch) {
  const MatchConfig cfg = Short(10.0);
  FrameLog log;
  const MatchResult a = RunMatch(cfg, 9, &log);
  ASSERT_FALSE(log.frames.empty());
  // The loop's cadence: one frame a period, captured at its start.
  for (std::size_t k = 0; k < log.frames.size(); ++k) {
    ASSERT_EQ(log.frames[k].tick, static_cast<std::int64_t>(k) * cfg.options.period_ms) << k;
  }
  MatchRunner r(cfg, 9);
  r.SetExternal(TeamColor::kYellow);
  std::size_t k = 0;
  for (; !r.done(); ++k) {
    ASSERT_LT(k, log.frames.size());
    const FrameLog::Frame& f = log.frames[k];
    ASSERT_EQ(Hash(r.world()), f.world) << "frame " << k;
    r.Sense();
    r.SetTeamCommands(TeamColor::kYellow, {f.commands[0], f.commands[1], f.commands[2]});
    r.Advance();
  }
  const MatchResult b = r.Finish();
  EXPECT_EQ(k, log.frames.size());
  EXPECT_EQ(b.frames, a.frames);
  EXPECT_EQ(b.final_hash, a.final_hash);
  EXPECT_EQ(b.home.goals, a.home.goals);
  EXPECT_EQ(b.away.goals, a.away.goals);
  EXPECT_EQ(b.home.shots, a.home.shots);
  EXPECT_EQ(b.kickoffs, a.kickoffs);
  // The match is not a standstill: the commands replayed did something.
  EXPECT_GT(a.home.shots + a.away.shots, 0);
}

// A caller that holds play (serve in a stoppage) senses again before Advance: that
// measures nothing more, so neither the samples nor the noise and fault draws (truth
// drops, drop bursts) nor the match they steer change.
TEST(RunnerTest, ASecondSenseBeforeAdvanceMeasuresNothing) {
  MatchOptions o;
  o.duration_s = 10.0;
  o.mode = Mode::kTruth;
  o.truth_noise.drop_rate = 0.2;
  o.faults.drop_burst_per_s = 0.5;
  o.faults.drop_burst_frames = 5;
  const MatchConfig cfg = BuildMatchConfig(o);
  const MatchResult a = RunMatch(cfg, 5, nullptr);
  MatchRunner r(cfg, 5);
  while (!r.done()) {
    r.Sense();
    const Estimates first = r.estimates();
    for (int k = 0; k < 3; ++k) r.Sense();
    ASSERT_EQ(r.estimates().tick, first.tick);
    ASSERT_EQ(r.estimates().measured, first.measured);
    r.Advance();
  }
  const MatchResult b = r.Finish();
  EXPECT_EQ(b.frames, a.frames);
  EXPECT_EQ(b.vision.ball_mm.n, a.vision.ball_mm.n);
  EXPECT_EQ(b.vision.frames_dropped, a.vision.frames_dropped);
  EXPECT_EQ(b.predictor_mm.n, a.predictor_mm.n);
  EXPECT_EQ(b.predictor_mm.rmse, a.predictor_mm.rmse);
  EXPECT_EQ(b.final_hash, a.final_hash);
  // One measurement a frame: each one not dropped found the ball.
  EXPECT_EQ(b.vision.ball_mm.n + b.vision.frames_dropped, b.frames);
  EXPECT_GT(b.vision.frames_dropped, 0);
}

// Yellow 2 alone on its side, a blue robot far off, referee off.
MatchConfig Apart(double s) {
  MatchOptions o;
  o.duration_s = s;
  o.mode = Mode::kTruth;
  o.referee = false;
  o.initial.explicit_robots = true;
  RobotSetup y, b;
  y.id = {TeamColor::kYellow, 2};
  y.pose = {-0.4, 0.3, 0.0};
  b.id = {TeamColor::kBlue, 0};
  b.pose = {0.6, -0.4, 0.0};
  o.initial.robots = {y, b};
  o.initial.ball = BallState{{0.5, -0.55}, {}};
  return BuildMatchConfig(o);
}

TEST(RunnerTest, AnExternalTeamMovesOnlyByTheCommandsHandedIn) {
  const MatchConfig cfg = Apart(2.0);
  MatchRunner idle(cfg, 3), driven(cfg, 3);
  idle.SetExternal(TeamColor::kYellow);
  driven.SetExternal(TeamColor::kYellow);
  EXPECT_TRUE(idle.external(TeamColor::kYellow));
  EXPECT_FALSE(idle.external(TeamColor::kBlue));
  const Pose2 start = idle.world().robots[2].pose;
  while (!idle.done()) {
    idle.Sense();
    idle.Advance();
    driven.Sense();
    driven.SetTeamCommands(TeamColor::kYellow, {WheelCommand{}, {}, {0.3, 0.3}});
    driven.Advance();
  }
  // No commands: yellow 2 stays where it was put.
  const Pose2 still = idle.world().robots[2].pose;
  const Pose2 moved = driven.world().robots[2].pose;
  EXPECT_NEAR(still.x, start.x, 0.01);
  EXPECT_NEAR(still.y, start.y, 0.01);
  // 0.3 m/s straight for ~1.9 s (35 ms latency, motor lag): about half a metre.
  EXPECT_GT(std::hypot(moved.x - start.x, moved.y - start.y), 0.4);
  // The blue side played in both: it is not external.
  EXPECT_THROW(driven.SetTeamCommands(TeamColor::kBlue, {}), std::logic_error);
}

TEST(RunnerTest, PlaceMovesBodiesAndRefusesOffPitchOnes) {
  MatchRunner r(Short(1.0), 1);
  r.Sense();
  r.Advance();
  WorldState s = r.world();
  s.ball.pos = {0.3, -0.2};
  s.ball.vel = {};
  s.tick = 12345;  // ignored: the clock is the runner's
  r.Place(s);
  EXPECT_EQ(r.world().ball.pos, (Vec2{0.3, -0.2}));
  EXPECT_NE(r.world().tick, 12345);
  s = r.world();
  s.robots[0].pose.x = 3.0;
  EXPECT_THROW(r.Place(s), std::invalid_argument);
  EXPECT_EQ(r.world().ball.pos, (Vec2{0.3, -0.2}));
}

}  // namespace
}  // namespace sb::match
