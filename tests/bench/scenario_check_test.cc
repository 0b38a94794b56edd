#include "bench/scenario_check.h"

#include <gtest/gtest.h>

#include "io/scenario_io.h"

namespace sb::bench {
namespace {

using io::ParseScenario;
using match::ControllerKind;
using match::PoseWithin;
using match::SetTestController;

TEST(ScenarioCheckTest, TestControllerAppliesToTheTestTeam) {
  Scenario s = ParseScenario("test_team: blue\ncontrollers: {blue: fuzzy}\n", "b.yaml");
  SetTestController(&s, ControllerKind::kProportional);
  EXPECT_EQ(s.options.blue_controller, ControllerKind::kProportional);
  EXPECT_EQ(s.options.yellow_controller, ControllerKind::kFuzzy);
}

TEST(ScenarioCheckTest, EvaluateChecksAndExpectedFailures) {
  Scenario s = ParseScenario(
      "expect: {goal_within_s: 4, shot_within_s: 3}\nexpect_fail_with: [proportional]\n", "e.yaml");
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.home.controller = ControllerKind::kFuzzy;
  r.away.color = TeamColor::kBlue;
  r.home.time_to_first_shot_s = 2.0;
  r.goals.push_back({3.5, TeamColor::kYellow, {0.76, 0}});
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  ScenarioOutcome o = Evaluate(s, r, probe);
  EXPECT_TRUE(o.expectations_met);
  EXPECT_TRUE(o.passed);
  EXPECT_FALSE(o.expected_failure);
  // The proportional controller is expected to fail: meeting the checks is an XPASS.
  SetTestController(&s, ControllerKind::kProportional);
  o = Evaluate(s, r, probe);
  EXPECT_TRUE(o.expected_failure);
  EXPECT_FALSE(o.passed);
  r.goals[0].time_s = 4.5;  // too late
  o = Evaluate(s, r, probe);
  EXPECT_FALSE(o.expectations_met);
  EXPECT_TRUE(o.passed);
}

TEST(ScenarioCheckTest, ProbeSeesReachedPoseAndRobotsLeavingThePitch) {
  Expectations e;
  PoseWithin p;
  p.robot = {TeamColor::kYellow, 0};
  p.pose = {0.1, 0.0, 0.0};
  p.s = 2.0;
  e.reach.push_back(p);
  ScenarioProbe probe(e, FieldGeometry{}, RobotParams{});
  WorldState w;
  for (auto& r : w.robots) r.active = false;
  w.robots[0].active = true;
  FrameInfo info;
  info.truth = &w;
  info.time_s = 0.5;
  w.robots[0].pose = {0.0, 0.0, 0.0};
  probe.OnFrame(info);
  EXPECT_FALSE(probe.reach_times()[0].has_value());
  info.time_s = 1.0;
  w.robots[0].pose = {0.105, 0.01, 0.05};
  probe.OnFrame(info);
  ASSERT_TRUE(probe.reach_times()[0].has_value());
  EXPECT_DOUBLE_EQ(*probe.reach_times()[0], 1.0);
  EXPECT_TRUE(probe.robots_inside());
  w.robots[0].pose = {0.0, 0.70, 0.0};
  probe.OnFrame(info);
  EXPECT_FALSE(probe.robots_inside());
}

// Fault checks from synthetic frames: frames to re-acquire after each burst, and how
// far a robot with a dead battery moves; both fail when the fault never happened.
TEST(ScenarioCheckTest, FaultChecksCountReacquisitionAndBatteryDrift) {
  Scenario s = ParseScenario(
      "expect: {reacquire_within_frames: 2, battery_out_moves_below_m: 0.05}\n", "f.yaml");
  EXPECT_EQ(s.expect.reacquire_within_frames, 2);
  ScenarioProbe none(s.expect, FieldGeometry{}, RobotParams{});
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.away.color = TeamColor::kBlue;
  ScenarioOutcome o = Evaluate(s, r, none);
  EXPECT_FALSE(o.expectations_met);  // no burst, no battery out: nothing was shown
  ASSERT_EQ(o.checks.size(), 3u);
  EXPECT_FALSE(o.checks[0].passed);
  EXPECT_FALSE(o.checks[1].passed);

  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  WorldState w;
  for (auto& rb : w.robots) rb.active = false;
  w.robots[1].active = true;
  FrameInfo info;
  info.truth = &w;
  // Burst of 2 frames, ball back on the 3rd frame after it (2 frames waited); then a
  // burst whose ball returns at once. The battery of robot 1 goes out at frame 1.
  const std::vector<std::pair<bool, bool>> frames = {// (burst dropped, ball measured)
                                                     {false, true},  {true, false},  {true, false},
                                                     {false, false}, {false, false}, {false, true},
                                                     {true, false},  {false, true}};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    info.burst_dropped = frames[k].first;
    info.ball_measured = frames[k].second ? std::optional<Vec2>(Vec2{0, 0}) : std::nullopt;
    info.battery_out[1] = k >= 1;
    w.robots[1].pose = {0.01 * static_cast<double>(k), 0.0, 0.0};  // 1 cm a frame
    probe.OnFrame(info);
  }
  EXPECT_EQ(probe.bursts(), 2);
  EXPECT_EQ(probe.worst_reacquire_frames(), 2);
  EXPECT_EQ(probe.batteries_out(), 1);
  EXPECT_NEAR(probe.battery_out_moved_m(), 0.06, 1e-12);  // frames 1..7
  o = Evaluate(s, r, probe);
  EXPECT_TRUE(o.checks[0].passed) << o.checks[0].measured;
  EXPECT_FALSE(o.checks[1].passed) << o.checks[1].measured;  // 6 cm >= 5 cm
  // A wait still open at the end counts as far as it got.
  info.battery_out[1] = true;
  for (int k = 0; k < 4; ++k) {
    info.burst_dropped = k == 0;
    info.ball_measured = std::nullopt;
    probe.OnFrame(info);
  }
  EXPECT_EQ(probe.worst_reacquire_frames(), 3);
}

// The later fault checks from synthetic frames: coasting through an occlusion, wheel
// commands against the limit, a removed robot still seen, slip and spike frames, and a
// camera step starting a re-acquisition wait.
TEST(ScenarioCheckTest, OcclusionLimitRemovalSlipAndSpikeChecks) {
  Scenario s = ParseScenario(
      "expect: {coasts_while_occluded: true, wheel_commands_within_limits: true,\n"
      "         removed_robots_gone: true, slip_frames_above: 1,\n"
      "         latency_spike_frames_above: 0, coasting_frames_above: 2,\n"
      "         reacquire_within_frames: 1}\n",
      "f.yaml");
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.away.color = TeamColor::kBlue;
  {
    ScenarioProbe none(s.expect, FieldGeometry{}, RobotParams{});
    const ScenarioOutcome o = Evaluate(s, r, none);
    EXPECT_FALSE(o.expectations_met);  // nothing happened: nothing was shown
  }
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  WorldState w;
  FrameInfo info;
  info.truth = &w;
  // frame 0: clean; 1-2: occluded, coasting; 3: ball back; 4: camera step, not found;
  // 5: found. Robot 3 removed from frame 1, slipping robot 0 in frames 2-3, a spike in 4.
  for (int k = 0; k < 6; ++k) {
    info.occluded = k == 1 || k == 2;
    info.ball_coasting = info.occluded || k == 4;
    info.camera_step = k == 4;
    info.ball_measured = (info.occluded || k == 4) ? std::nullopt : std::optional<Vec2>(Vec2{});
    info.removed[3] = k >= 1;
    w.robots[3].active = k <= 1;
    info.slipping[0] = k == 2 || k == 3;
    info.latency_spike_ms = k == 4 ? 70 : 0;
    info.commands[0] = {1.2, -1.2};
    probe.OnFrame(info);
  }
  EXPECT_EQ(probe.occluded_frames(), 2);
  EXPECT_EQ(probe.occluded_measured(), 0);
  EXPECT_EQ(probe.occluded_not_coasting(), 0);
  EXPECT_EQ(probe.coasting_frames(), 3);
  EXPECT_EQ(probe.gaps(), 1);
  EXPECT_EQ(probe.camera_steps(), 1);
  EXPECT_EQ(probe.worst_reacquire_frames(), 1);
  EXPECT_EQ(probe.robots_removed(), 1);
  EXPECT_EQ(probe.removed_seen_frames(), 0);
  EXPECT_EQ(probe.slip_frames(), 2);
  EXPECT_EQ(probe.latency_spike_frames(), 1);
  EXPECT_EQ(probe.commands_over_limit(), 0);
  ScenarioOutcome o = Evaluate(s, r, probe);
  for (const auto& c : o.checks) EXPECT_TRUE(c.passed) << c.name << ": " << c.measured;
  // A command over the limit, a measured occluded ball, a removed robot seen again.
  info.commands[1] = {1.3, 0.0};
  info.occluded = true;
  info.ball_coasting = false;
  info.ball_measured = Vec2{};
  info.robots_measured[3] = Pose2{};
  probe.OnFrame(info);
  EXPECT_EQ(probe.commands_over_limit(), 1);
  EXPECT_EQ(probe.removed_seen_frames(), 1);
  o = Evaluate(s, r, probe);
  int failed = 0;
  for (const auto& c : o.checks) failed += !c.passed;
  EXPECT_EQ(failed, 3);  // occlusion, limits, removal
}

}  // namespace
}  // namespace sb::bench
