#include "match/match.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <thread>

#include "common/rng.h"
#include "io/record.h"
#if SB_WITH_OSMESA
#include "sim/camera/renderer.h"
#endif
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

TEST(VisionAssetsCacheTest, AHitReturnsTheSameObjectsAndAnotherSceneOthers) {
  MatchOptions o;
  o.mode = Mode::kVision;
  const MatchConfig c = BuildMatchConfig(o);
  VisionAssetsCache cache;
  const auto a = cache.Get(c);
  EXPECT_EQ(cache.Get(c), a);
  EXPECT_EQ(cache.size(), 1u);
  // Flicker is drawn per frame: not part of the static scene, so the same assets.
  MatchConfig flicker = c;
  flicker.camera.imperfections.flicker = 0.05;
  EXPECT_EQ(cache.Get(flicker), a);
  // Vignetting is baked into the static picture: a new scene.
  MatchConfig vignette = c;
  vignette.camera.imperfections.vignetting = 0.1;
  const auto b = cache.Get(vignette);
  EXPECT_NE(b, a);
  EXPECT_NE(b->scene, a->scene);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(VisionAssetsCacheTest, SharedAssetsGiveTheRecordsOfPrivateOnesOnAnyThread) {
  MatchOptions o;
  o.mode = Mode::kVision;
  o.duration_s = 1.0;
  o.two_halves = false;
  const MatchConfig own = BuildMatchConfig(o);  // builds its assets per match
  MatchConfig shared = own;
  shared.assets = std::make_shared<VisionAssetsCache>();
  auto record = [](const MatchResult& r) { return io::ToJson({{}, r}, false).dump(); };
  const std::string a = record(RunMatch(own, 11)), b = record(RunMatch(own, 12));
  std::string sa, sb;
  std::thread t1([&] { sa = record(RunMatch(shared, 11)); });
  std::thread t2([&] { sb = record(RunMatch(shared, 12)); });
  t1.join();
  t2.join();
  EXPECT_EQ(sa, a);
  EXPECT_EQ(sb, b);
  EXPECT_NE(a, b);
  EXPECT_EQ(shared.assets->size(), 1u);
  EXPECT_EQ(record(RunMatch(shared, 11)), a);  // a third match, cache hit
}

TEST(WindowedRenderTest, VisionResultsAreThoseOfFullFrames) {
  MatchOptions o;
  o.mode = Mode::kVision;
  o.duration_s = 4.0;
  o.two_halves = false;
  MatchConfig windowed = BuildMatchConfig(o);
  MatchConfig full = windowed;
  full.windowed_render = false;
  const MatchResult a = RunMatch(windowed, 21), b = RunMatch(full, 21);
  EXPECT_EQ(io::ToJson({{}, a}, false).dump(), io::ToJson({{}, b}, false).dump());
  EXPECT_GT(a.timing.windowed_rate, 0.8);  // tracking most of the time
  EXPECT_LT(a.timing.windowed_rate, 1.0);  // the first frame searches the whole image
  EXPECT_EQ(b.timing.windowed_rate, 0.0);
}

// Renders each frame of a match twice, whole and in windows round every body,
// and compares every filled pixel.
class WindowedVersusFull : public MatchObserver {
 public:
  WindowedVersusFull(const MatchConfig& c, std::uint64_t seed)
      : renderer_(c.camera, Derive(seed, kCameraSeedStream)) {}
  void OnFrame(const FrameInfo& f) override {
    const WorldState& s = *f.truth;
    const camera::Frame full = renderer_.Render(s);
    std::vector<cv::Rect> windows;
    auto around = [&](double x, double y, int half) {
      const cv::Point2d p = renderer_.Project({x, y, 0.05});
      windows.emplace_back(static_cast<int>(p.x) - half, static_cast<int>(p.y) - half, 2 * half,
                           2 * half);
    };
    around(s.ball.pos.x, s.ball.pos.y, 40);
    for (const RobotState& r : s.robots) around(r.pose.x, r.pose.y, 25);
    const camera::Frame part = renderer_.RenderWindows(s, windows);
    ASSERT_EQ(full.dropped, part.dropped);
    if (full.dropped) return;
    ++frames_;
    partial_ += part.valid.count() < part.valid.cols() * part.valid.rows() ? 1 : 0;
    for (int v = 0; v < full.bgr.rows; ++v) {
      for (int u = 0; u < full.bgr.cols; ++u) {
        if (!part.valid.Covers(u, v)) continue;
        ++pixels_;
        if (part.bgr.at<cv::Vec3b>(v, u) != full.bgr.at<cv::Vec3b>(v, u)) ++differ_;
      }
    }
  }
  camera::Renderer renderer_;
  long frames_ = 0, partial_ = 0, pixels_ = 0, differ_ = 0;
};

TEST(WindowedRenderTest, EveryFilledPixelOfAMatchIsTheFullRendersPixel) {
  MatchOptions o;
  o.mode = Mode::kTruth;  // the loop only supplies world states; both renders are here
  o.duration_s = 3.0;
  o.two_halves = false;
  MatchConfig c = BuildMatchConfig(o);
  c.camera.imperfections.drop_rate = 0.05;
  WindowedVersusFull check(c, 4);
  RunMatch(c, 4, &check);
  EXPECT_GT(check.frames_, 70);
  EXPECT_EQ(check.partial_, check.frames_);
  EXPECT_GT(check.pixels_, 10000 * check.frames_);
  EXPECT_EQ(check.differ_, 0);
}
#endif

}  // namespace
}  // namespace sb::match
