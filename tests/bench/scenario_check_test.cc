#include "bench/scenario_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "common/rng.h"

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

// expect_fail_with names the checks that must fail: the scenario passes only when exactly
// those fail (for that controller), and the invariant must hold whatever the controller.
TEST(ScenarioCheckTest, ExpectedFailuresMustBeExactlyTheNamedChecks) {
  Scenario s = ParseScenario(
      "expect: {goal_within_s: 4, shot_within_s: 3}\n"
      "expect_fail_with: {proportional: [goal_within_s]}\n",
      "e.yaml");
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
  // Proportional must fail goal_within_s: meeting every check is a failure.
  SetTestController(&s, ControllerKind::kProportional);
  o = Evaluate(s, r, probe);
  EXPECT_TRUE(o.expected_failure);
  EXPECT_FALSE(o.passed);
  r.goals[0].time_s = 4.5;  // too late: exactly the named check fails
  o = Evaluate(s, r, probe);
  EXPECT_FALSE(o.expectations_met);
  EXPECT_TRUE(o.passed);
  r.home.time_to_first_shot_s = 3.5;  // and a check not named fails too
  o = Evaluate(s, r, probe);
  EXPECT_FALSE(o.passed);
  // The fuzzy controller has nothing to fail: both late is a plain failure.
  SetTestController(&s, ControllerKind::kFuzzy);
  EXPECT_FALSE(Evaluate(s, r, probe).passed);
}

// One name per check, in one order, at load (match::CheckNames: what min_rate and
// expect_fail_with may name) and in Evaluate (what the tally counts).
TEST(ScenarioCheckTest, CheckNamesAreTheNamesEvaluateGives) {
  const Scenario s = ParseScenario(
      "mode: vision\n"
      "expect:\n"
      "  goal_within_s: 4\n  shot_within_s: 3\n  touch_within_s: 2\n  no_goal: true\n"
      "  no_goal_against: blue\n  ball_error_mm_p95_below: 5\n"
      "  predictor_error_mm_p95_below: 9\n  ball_found_rate_above: 0.9\n"
      "  free_ball_within_s: 3\n  robot_contact_within_s: 1\n  robot_overlap_mm_below: 3\n"
      "  reacquire_within_frames: 1\n  coasting_frames_above: 2\n"
      "  coasting_error_mm_p95_below: 20\n  coasts_while_occluded: true\n"
      "  removed_robots_gone: true\n  battery_out_moves_below_m: 0.1\n"
      "  robot_reaches_pose_within_s:\n"
      "    - {robot: yellow1, pose: [0, 0], s: 2}\n"
      "    - {robot: yellow2, pose: [0.1, 0], s: 2}\n",
      "n.yaml");
  const std::vector<std::string> names = match::CheckNames(s.expect);
  EXPECT_EQ(names.size(), 20u);
  EXPECT_NE(std::find(names.begin(), names.end(), "robot_reaches_pose_within_s.2"), names.end());
  EXPECT_EQ(names.back(), "robots_stay_inside");
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.away.color = TeamColor::kBlue;
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  const ScenarioOutcome o = Evaluate(s, r, probe);
  std::vector<std::string> evaluated;
  for (const auto& c : o.checks) evaluated.push_back(c.name);
  EXPECT_EQ(evaluated, names);
}

TEST(ScenarioCheckTest, ScenarioSeedsDeriveFromTheBaseSeed) {
  EXPECT_EQ(match::ScenarioSeed(14, 0), 14u);  // seeds: 1 plays the match of seed:
  EXPECT_EQ(match::ScenarioSeed(14, 1), Derive(14, match::kScenarioSeedStream + 1));
  std::set<std::uint64_t> seen;
  for (int k = 0; k < 100; ++k) seen.insert(match::ScenarioSeed(14, k));
  EXPECT_EQ(seen.size(), 100u);
  EXPECT_NE(match::ScenarioSeed(14, 1), match::ScenarioSeed(15, 1));
}

// One seed's outcome of goal_within_s: 4 and shot_within_s: 2, each passing or not.
ScenarioOutcome SeedOutcome(const Scenario& s, bool goal, bool shot, double goal_s) {
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.away.color = TeamColor::kBlue;
  r.goals.push_back({goal ? goal_s : 9.0, TeamColor::kYellow, {0.76, 0}});
  r.home.time_to_first_shot_s = shot ? 1.0 : 5.0;
  const ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  return Evaluate(s, r, probe);
}

// The pass rule over seeds: with a min_rate the Wilson 95 % lower bound of passes / seeds
// must reach it; without one every seed must pass. A must-fail check fails the scenario
// when it meets the rule.
TEST(ScenarioCheckTest, RatesPassOnTheWilsonLowerBound) {
  const Scenario s = ParseScenario(
      "seeds: 10\n"
      "expect: {goal_within_s: 4, shot_within_s: 2}\n"
      "min_rate: {goal_within_s: 0.55}\n",
      "r.yaml");
  // 9 of 10: Wilson lower bound 0.596 >= 0.55. 8 of 10: 0.490 < 0.55.
  for (const int goals : {10, 9, 8}) {
    ScenarioTally t(s, ControllerKind::kFuzzy);
    for (int k = 0; k < 10; ++k) {
      t.Add(100 + k, SeedOutcome(s, k < goals, true, 1.0 + 0.1 * k));
    }
    const ScenarioRates r = t.Finish();
    ASSERT_EQ(r.checks.size(), 3u);
    const CheckRate& g = r.checks[0];
    EXPECT_EQ(g.name, "goal_within_s");
    EXPECT_EQ(g.passes, goals);
    EXPECT_EQ(g.seeds, 10);
    EXPECT_NEAR(g.wilson.lo, Wilson(goals, 10).lo, 1e-15);
    EXPECT_EQ(g.met, goals >= 9) << goals;
    EXPECT_EQ(r.passed, goals >= 9) << goals;
    EXPECT_EQ(g.failed_seeds.size(), static_cast<std::size_t>(10 - goals));
    if (goals < 10) {
      EXPECT_EQ(g.failed_seeds[0], static_cast<std::uint64_t>(100 + goals));
    }
    EXPECT_EQ(g.values.size(), 10u);  // the late goals have a time too
    EXPECT_TRUE(r.checks[1].met);     // shot: every seed
  }
  // Without a min_rate one failing seed in ten fails the check.
  ScenarioTally t(s, ControllerKind::kFuzzy);
  for (int k = 0; k < 10; ++k) t.Add(k, SeedOutcome(s, true, k != 3, 1.0));
  ScenarioRates r = t.Finish();
  EXPECT_FALSE(r.checks[1].met);
  EXPECT_EQ(r.checks[1].failed_seeds, std::vector<std::uint64_t>{3});
  EXPECT_FALSE(r.passed);
  EXPECT_NE(RatesText(r, "truth")
                .find("FAIL  shot_within_s: 9/10 seeds, rate 0.90, Wilson 95 % "
                      "[0.60, 0.98], every seed needed"),
            std::string::npos)
      << RatesText(r, "truth");
  // An invariant violation in any seed fails the scenario.
  ScenarioTally v(s, ControllerKind::kFuzzy);
  for (int k = 0; k < 10; ++k) {
    v.Add(k, SeedOutcome(s, true, true, 1.0));
    v.AddViolations(k, k == 7 ? 2 : 0,
                    k == 7 ? std::vector<std::string>{"t=1 s: x"} : std::vector<std::string>{});
  }
  r = v.Finish();
  EXPECT_EQ(r.invariant_violations, 2);
  EXPECT_EQ(r.violations, std::vector<std::string>{"seed 7: t=1 s: x"});
  EXPECT_FALSE(r.passed);
}

TEST(ScenarioCheckTest, MustFailChecksAreCountedOverTheSeeds) {
  const Scenario s = ParseScenario(
      "seeds: 10\n"
      "expect: {goal_within_s: 4, shot_within_s: 2}\n"
      "min_rate: {goal_within_s: 0.55}\n"
      "expect_fail_with: {proportional: [goal_within_s]}\n",
      "x.yaml");
  for (const int goals : {10, 9, 8, 0}) {
    ScenarioTally t(s, ControllerKind::kProportional);
    for (int k = 0; k < 10; ++k) t.Add(k, SeedOutcome(s, k < goals, true, 1.0));
    const ScenarioRates r = t.Finish();
    EXPECT_TRUE(r.expected_failure);
    EXPECT_TRUE(r.checks[0].must_fail);
    EXPECT_FALSE(r.checks[1].must_fail);
    EXPECT_EQ(r.passed, goals < 9) << goals;  // 8 of 10 does not show the rate: a failure
  }
  // The JSON carries per check successes/N, rate and interval.
  ScenarioTally t(s, ControllerKind::kProportional);
  for (int k = 0; k < 10; ++k) t.Add(k, SeedOutcome(s, k < 2, true, 2.0 + k));
  const nlohmann::json j = RatesJson<nlohmann::json>(t.Finish());
  EXPECT_TRUE(j.at("passed").get<bool>());
  const nlohmann::json& g = j.at("checks").at(0);
  EXPECT_EQ(g.at("successes"), 2);
  EXPECT_EQ(g.at("seeds"), 10);
  EXPECT_DOUBLE_EQ(g.at("rate").get<double>(), 0.2);
  EXPECT_NEAR(g.at("wilson95").at(0).get<double>(), Wilson(2, 10).lo, 1e-15);
  EXPECT_DOUBLE_EQ(g.at("min_rate").get<double>(), 0.55);
  EXPECT_FALSE(g.at("met").get<bool>());
  EXPECT_DOUBLE_EQ(g.at("values").at("max").get<double>(), 9.0);  // the late goals
  EXPECT_TRUE(j.at("checks").at(1).at("min_rate").is_null());
}

// Under a min_rate's reach at load is what the tally can show: seeds: 35 reaches 0.9
// (35 / (35 + z^2) = 0.901), 34 does not (io/scenario_io.cc refuses it).
TEST(ScenarioCheckTest, TheLoadTimeReachOfAMinRateIsWilsonsAllPassBound) {
  EXPECT_GE(Wilson(35, 35).lo, 0.9);
  EXPECT_LT(Wilson(34, 34).lo, 0.9);
  EXPECT_NO_THROW(
      ParseScenario("seeds: 35\nexpect: {no_goal: true}\nmin_rate: {no_goal: 0.9}\n", "a.yaml"));
  EXPECT_THROW(
      ParseScenario("seeds: 34\nexpect: {no_goal: true}\nmin_rate: {no_goal: 0.9}\n", "a.yaml"),
      io::ConfigError);
}

TEST(ScenarioCheckTest, ValuesTextGivesMedianP95AndMax) {
  CheckRate c;
  c.seeds = 5;
  c.unit = "s";
  c.values = {1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(ValuesText(c), "median 2.500 s, p95 3.850 s, max 4.000 s (none in 1 seeds)");
  c.values.clear();
  EXPECT_EQ(ValuesText(c), "");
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
      "mode: vision\nexpect: {reacquire_within_frames: 2, battery_out_moves_below_m: 0.05}\n",
      "f.yaml");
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

// The later fault checks from synthetic frames: coasting through an occlusion (and the
// estimate's error then), a removed robot still seen, and a camera step starting a
// re-acquisition wait.
TEST(ScenarioCheckTest, OcclusionCoastingRemovalAndCameraStepChecks) {
  Scenario s = ParseScenario(
      "mode: vision\n"
      "expect: {coasts_while_occluded: true, removed_robots_gone: true,\n"
      "         coasting_frames_above: 2, coasting_error_mm_p95_below: 30,\n"
      "         reacquire_within_frames: 1}\n",
      "f.yaml");
  MatchResult r;
  r.home.color = TeamColor::kYellow;
  r.away.color = TeamColor::kBlue;
  {
    ScenarioProbe none(s.expect, FieldGeometry{}, RobotParams{});
    const ScenarioOutcome o = Evaluate(s, r, none);
    EXPECT_FALSE(o.expectations_met);  // nothing happened: nothing was shown
    for (const auto& c : o.checks) {
      if (c.name != "robots_stay_inside") {
        EXPECT_FALSE(c.passed) << c.name;
      }
    }
  }
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  WorldState w;
  FrameInfo info;
  info.truth = &w;
  // frame 0: clean; 1-2: occluded, coasting; 3: ball back; 4: camera step, not found;
  // 5: found. Robot 3 removed from frame 1. The ball rolls 1 cm a frame; the estimate
  // trails it by 1, 2 and 3 cm in the coasting frames.
  for (int k = 0; k < 6; ++k) {
    info.occluded = k == 1 || k == 2;
    info.ball_coasting = info.occluded || k == 4;
    info.camera_step = k == 4;
    info.ball_measured = (info.occluded || k == 4) ? std::nullopt : std::optional<Vec2>(Vec2{});
    info.removed[3] = k >= 1;
    w.robots[3].active = k <= 1;
    w.ball.pos = {0.01 * k, 0.0};
    info.ball_estimate.pos = {0.01 * k - (k == 4 ? 0.03 : 0.01 * k), 0.0};
    probe.OnFrame(info);
  }
  EXPECT_EQ(probe.occluded_frames(), 2);
  EXPECT_EQ(probe.occluded_measured(), 0);
  EXPECT_EQ(probe.occluded_not_coasting(), 0);
  EXPECT_EQ(probe.coasting_frames(), 3);
  ASSERT_EQ(probe.coasting_errors_mm().size(), 3u);
  EXPECT_NEAR(probe.coasting_errors_mm()[0], 10.0, 1e-9);
  EXPECT_NEAR(probe.coasting_errors_mm()[2], 30.0, 1e-9);
  EXPECT_EQ(probe.gaps(), 1);
  EXPECT_EQ(probe.camera_steps(), 1);
  EXPECT_EQ(probe.worst_reacquire_frames(), 1);
  EXPECT_EQ(probe.robots_removed(), 1);
  EXPECT_EQ(probe.removed_seen_frames(), 0);
  ScenarioOutcome o = Evaluate(s, r, probe);
  for (const auto& c : o.checks) {
    // p95 of {10, 20, 30} mm is 29 mm: under 30.
    EXPECT_TRUE(c.passed) << c.name << ": " << c.measured;
  }
  // A measured occluded ball, a removed robot seen again, the estimate 5 cm off.
  info.occluded = true;
  info.ball_coasting = true;
  info.ball_measured = Vec2{};
  info.robots_measured[3] = Pose2{};
  info.ball_estimate.pos = w.ball.pos + Vec2{0.05, 0.0};
  probe.OnFrame(info);
  EXPECT_EQ(probe.removed_seen_frames(), 1);
  o = Evaluate(s, r, probe);
  std::vector<std::string> failed;
  for (const auto& c : o.checks) {
    if (!c.passed) failed.push_back(c.name);
  }
  EXPECT_EQ(failed, (std::vector<std::string>{"coasting_error_mm_p95_below",
                                              "coasts_while_occluded", "removed_robots_gone"}));
}

// The coasting error leaves out a blind spell's frames from a robot's touch on (the
// predictor cannot know that kick), and counts again from the next blind spell.
TEST(ScenarioCheckTest, CoastingErrorLeavesOutTheFramesAfterABlindTouch) {
  const Scenario s =
      ParseScenario("expect: {coasting_error_mm_p95_below: 30, touch_within_s: 5}\n", "c.yaml");
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  WorldState w;
  for (auto& rb : w.robots) rb.active = false;
  w.robots[1].active = true;
  w.robots[1].pose = {0.0, 0.05, 0.0};  // within reach of the ball
  FrameInfo info;
  info.truth = &w;
  // (coasting, ball speed, estimate error in m): frame 2 is kicked in a blind spell, which
  // goes on to frame 3; frame 5 is blind again.
  const std::vector<std::tuple<bool, double, double>> frames = {
      {false, 0.0, 0.0}, {true, 0.0, 0.01}, {true, 1.0, 0.2},
      {true, 1.0, 0.3},  {false, 1.0, 0.0}, {true, 1.0, 0.02}};
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto [coasting, v, err] = frames[k];
    info.time_s = 0.035 * static_cast<double>(k);
    info.ball_coasting = coasting;
    w.ball.vel = {v, 0.0};
    info.ball_estimate.pos = w.ball.pos + Vec2{err, 0.0};
    probe.OnFrame(info);
  }
  EXPECT_EQ(probe.coasting_frames(), 4);
  ASSERT_EQ(probe.coasting_errors_mm().size(), 2u);
  EXPECT_NEAR(probe.coasting_errors_mm()[0], 10.0, 1e-9);
  EXPECT_NEAR(probe.coasting_errors_mm()[1], 20.0, 1e-9);
  ASSERT_TRUE(probe.first_touch_s()[0].has_value());  // the kick was a touch
  EXPECT_NEAR(*probe.first_touch_s()[0], 0.07, 1e-12);
  MatchResult r;
  const ScenarioOutcome o = Evaluate(s, r, probe);
  ASSERT_EQ(o.checks[1].name, "coasting_error_mm_p95_below");
  EXPECT_TRUE(o.checks[1].passed) << o.checks[1].measured;  // 20 mm, not 300
}

// A pose reached after its limit is a failure with the time it was reached (the figure
// a deadline is measured from).
TEST(ScenarioCheckTest, APoseReachedLateFailsWithItsTime) {
  const Scenario s = ParseScenario(
      "expect:\n  robot_reaches_pose_within_s: {robot: yellow0, pose: [0.1, 0], s: 1}\n", "p.yaml");
  ScenarioProbe probe(s.expect, FieldGeometry{}, RobotParams{});
  WorldState w;
  FrameInfo info;
  info.truth = &w;
  for (auto& rb : w.robots) rb.active = false;
  w.robots[0].active = true;
  w.robots[0].pose = {0.1, 0.0, 0.0};
  info.time_s = 1.5;
  probe.OnFrame(info);
  MatchResult r;
  const ScenarioOutcome o = Evaluate(s, r, probe);
  ASSERT_EQ(o.checks[0].name, "robot_reaches_pose_within_s");
  EXPECT_FALSE(o.checks[0].passed);
  ASSERT_TRUE(o.checks[0].value.has_value());
  EXPECT_DOUBLE_EQ(*o.checks[0].value, 1.5);
}

}  // namespace
}  // namespace sb::bench
