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

}  // namespace
}  // namespace sb::bench
