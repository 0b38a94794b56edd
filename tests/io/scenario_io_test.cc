#include "io/scenario_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/angle.h"

namespace sb::io {
namespace {

using match::ControllerKind;
using match::Mode;

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioIoTest, ReadsPlacementOptionsAndExpectations) {
  const Scenario s = ParseScenario(R"(
name: shot
seed: 7
mode: truth
duration_s: 6
latency_ms: 70
controllers: {yellow: proportional, blue: fuzzy}
keeper_controllers: {blue: proportional}
referee: {two_halves: false, stuck_s: 2}
camera: {noise_sigma: 8, drop_rate: 0.1}
truth_noise: {pos_sigma_mm: 2, heading_sigma_deg: 1}
ball: {pos: [0.3, 0.1], vel: [-0.5, 0]}
robots:
  - {robot: yellow1, pose: [-0.2, 0.0, 90], vel: [0.1, 0, 0]}
  - {robot: blue0, pose: [0.7, 0.0, 180], goto: [0.6, 0.1, 0]}
expect:
  goal_within_s: 5
  no_goal_against: yellow
  robot_reaches_pose_within_s: {robot: blue0, pose: [0.6, 0.1, 0], tol_m: 0.03, tol_deg: 10, s: 3}
seeds: 40
min_rate: {goal_within_s: 0.8}
expect_fail_with: {proportional: [goal_within_s, robot_reaches_pose_within_s]}
)",
                                   "s.yaml");
  EXPECT_EQ(s.name, "shot");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.options.mode, Mode::kTruth);
  EXPECT_EQ(s.options.latency_ms, 70);
  EXPECT_EQ(s.options.yellow_controller, ControllerKind::kProportional);
  EXPECT_EQ(s.options.blue_keeper_controller, ControllerKind::kProportional);
  EXPECT_FALSE(s.options.yellow_keeper_controller.has_value());
  EXPECT_FALSE(s.options.two_halves);
  EXPECT_DOUBLE_EQ(*s.options.stuck_s, 2.0);
  EXPECT_DOUBLE_EQ(*s.options.camera.noise_sigma, 8.0);
  EXPECT_DOUBLE_EQ(s.options.truth_noise.pos_sigma_m, 0.002);
  EXPECT_NEAR(s.options.truth_noise.heading_sigma_rad, DegToRad(1.0), 1e-12);
  ASSERT_TRUE(s.options.initial.ball.has_value());
  EXPECT_DOUBLE_EQ(s.options.initial.ball->vel.x, -0.5);
  EXPECT_TRUE(s.options.initial.explicit_robots);
  ASSERT_EQ(s.options.initial.robots.size(), 2u);
  EXPECT_NEAR(s.options.initial.robots[0].pose.theta, kPi / 2, 1e-12);
  EXPECT_EQ(s.options.initial.robots[1].id, (RobotId{TeamColor::kBlue, 0}));
  ASSERT_TRUE(s.options.initial.robots[1].goto_target.has_value());
  ASSERT_TRUE(s.expect.goal_within.has_value());
  EXPECT_EQ(s.expect.goal_within->team, TeamColor::kYellow);
  EXPECT_DOUBLE_EQ(s.expect.goal_within->s, 5.0);
  EXPECT_EQ(s.expect.no_goal_against, TeamColor::kYellow);
  ASSERT_EQ(s.expect.reach.size(), 1u);
  EXPECT_NEAR(s.expect.reach[0].tol_rad, DegToRad(10.0), 1e-12);
  EXPECT_EQ(s.seeds, 40);
  EXPECT_EQ(s.min_rate, (std::map<std::string, double>{{"goal_within_s", 0.8}}));
  ASSERT_EQ(s.expect_fail_with.size(), 1u);
  EXPECT_EQ(s.expect_fail_with.at(ControllerKind::kProportional),
            (std::vector<std::string>{"goal_within_s", "robot_reaches_pose_within_s"}));
}

TEST(ScenarioIoTest, UnknownKeysAndBadValuesNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("seed: 1\nspeed: 3\n"), "s.yaml:2: speed: unknown key");
  EXPECT_EQ(ErrorOf("camera:\n  noise: 3\n"), "s.yaml:2: camera.noise: unknown key");
  EXPECT_NE(ErrorOf("duration_s: -1\n").find("s.yaml:1: duration_s: must be in"),
            std::string::npos);
  EXPECT_NE(ErrorOf("mode: video\n").find("s.yaml:1: mode:"), std::string::npos);
  EXPECT_NE(ErrorOf("controllers: {yellow: pid}\n").find("controllers.yellow"), std::string::npos);
  EXPECT_NE(ErrorOf("robots:\n  - {robot: red0, pose: [0, 0, 0]}\n").find("s.yaml:2: robots.robot"),
            std::string::npos);
  EXPECT_NE(ErrorOf("robots:\n  - {robot: yellow0, pose: [0, 0]}\n").find("robots.pose"),
            std::string::npos);
  EXPECT_NE(ErrorOf("ball: {pos: [0, .nan]}\n").find("ball.pos"), std::string::npos);
  EXPECT_NE(ErrorOf("expect: {goal_within: 3}\n").find("expect.goal_within: unknown key"),
            std::string::npos);
  // Choices are named with every allowed value, from the one table of the enum.
  EXPECT_EQ(ErrorOf("predictor: ukf\n"), "s.yaml:1: predictor: 'ukf' is not kalman | gh");
  EXPECT_EQ(ErrorOf("controllers: {blue: pid}\n"),
            "s.yaml:1: controllers.blue: 'pid' is not fuzzy | proportional");
  EXPECT_NE(ErrorOf("seed: [1\n").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(ErrorOf("truth_noise: {pos_sigma_mm: abc}\n").find("truth_noise.pos_sigma_mm"),
            std::string::npos);
}

// seeds, min_rate and expect_fail_with: bad values, unknown check names and rules that
// could not fail (or not pass) are refused with the file, line and key.
TEST(ScenarioIoTest, SeedsRatesAndExpectedFailuresAreCheckedWithTheirLine) {
  const std::string e = "expect:\n  goal_within_s: 5\n  touch_within_s: 3\n";
  EXPECT_EQ(ErrorOf("seeds: 0\n"), "s.yaml:1: seeds: must be in [1, 10000]");
  EXPECT_EQ(ErrorOf("seeds: 2.5\n"), "s.yaml:1: seeds: has the wrong type");
  EXPECT_EQ(ErrorOf("seeds: 20\n" + e + "min_rate:\n  goal_within_s: 1.5\n"),
            "s.yaml:6: min_rate.goal_within_s: must be in (0, 1] (a min of 0 passes by "
            "construction)");
  EXPECT_EQ(ErrorOf("seeds: 20\n" + e + "min_rate: {goal_within_s: -0.1}\n"),
            "s.yaml:5: min_rate.goal_within_s: must be in (0, 1] (a min of 0 passes by "
            "construction)");
  EXPECT_NE(ErrorOf("seeds: 20\n" + e + "min_rate: {goal_within_s: 0}\n").find("(0, 1]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("seeds: 20\n" + e + "min_rate: {goal_within_s: .nan}\n")
                .find("s.yaml:5: min_rate.goal_within_s: must be in (0, 1]"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("seeds: 20\n" + e + "min_rate: {goal_within: 0.5}\n"),
            "s.yaml:5: min_rate.goal_within: 'goal_within' is not a check of this scenario "
            "(its checks: goal_within_s, touch_within_s)");
  EXPECT_EQ(ErrorOf("seeds: 20\n" + e + "min_rate: {robots_stay_inside: 0.5}\n"),
            "s.yaml:5: min_rate.robots_stay_inside: robots_stay_inside is an invariant: it "
            "must hold in every seed whatever the controller");
  // 10 of 10 seeds give a Wilson lower bound of 0.722: 0.9 needs 35 seeds; 1 never passes.
  EXPECT_EQ(ErrorOf("seeds: 10\n" + e + "min_rate: {goal_within_s: 0.9}\n"),
            "s.yaml:5: min_rate.goal_within_s: cannot pass with seeds: 10 (10 of 10 give a "
            "Wilson 95 % lower bound of 0.722); needs seeds: 35 or more");
  EXPECT_NE(ErrorOf("seeds: 10\n" + e + "min_rate: {goal_within_s: 1}\n")
                .find("no number of seeds shows a rate of 1"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("seeds: 35\n" + e + "min_rate: {goal_within_s: 0.9}\n"), "");

  EXPECT_EQ(ErrorOf(e + "expect_fail_with: [proportional]\n"),
            "s.yaml:4: expect_fail_with: expected {controller: [check, ...]}: the checks that "
            "must fail with that controller, e.g. {proportional: [goal_within_s]}");
  EXPECT_EQ(ErrorOf(e + "expect_fail_with: {pid: [goal_within_s]}\n"),
            "s.yaml:4: expect_fail_with.pid: 'pid' is not fuzzy | proportional");
  EXPECT_EQ(ErrorOf(e + "expect_fail_with:\n  proportional: [goal_within_s, shot_within_s]\n"),
            "s.yaml:5: expect_fail_with.proportional: 'shot_within_s' is not a check of this "
            "scenario (its checks: goal_within_s, touch_within_s)");
  EXPECT_EQ(ErrorOf(e + "expect_fail_with: {fuzzy: []}\n"),
            "s.yaml:4: expect_fail_with.fuzzy: expected a non-empty list of the checks that "
            "must fail");
  EXPECT_EQ(ErrorOf(e + "expect_fail_with: {fuzzy: [goal_within_s, goal_within_s]}\n"),
            "s.yaml:4: expect_fail_with.fuzzy: 'goal_within_s' is listed twice");
  EXPECT_NE(ErrorOf(e + "expect_fail_with: {fuzzy: [robots_stay_inside]}\n")
                .find("s.yaml:4: expect_fail_with.fuzzy: robots_stay_inside is an invariant"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("expect_fail_with: {fuzzy: [goal_within_s]}\n"),
            "s.yaml:1: expect_fail_with.fuzzy: 'goal_within_s' is not a check of this scenario "
            "(it has none)");
  // Match configs take no seeds (bench and match have --seed and --matches).
  EXPECT_THROW(
      {
        const std::string path = testing::TempDir() + "/cfg_seeds.yaml";
        std::ofstream(path) << "seeds: 3\n";
        LoadMatchConfigFile(path);
      },
      ConfigError);
}

// Checks that could not fail are refused: the retired ones with where their test went,
// and the re-acquisition and occlusion checks in truth mode.
TEST(ScenarioIoTest, ChecksThatCannotFailAreRefused) {
  EXPECT_EQ(ErrorOf("expect: {slip_frames_above: 0}\n"),
            "s.yaml:1: expect.slip_frames_above: removed: it only showed that the slip "
            "injector ran (tests/match/faults_test.cc tests it)");
  EXPECT_NE(ErrorOf("expect:\n  latency_spike_frames_above: 0\n")
                .find("s.yaml:2: expect.latency_spike_frames_above: removed"),
            std::string::npos);
  EXPECT_NE(ErrorOf("expect: {wheel_commands_within_limits: true}\n").find("--check-invariants"),
            std::string::npos);
  EXPECT_NE(ErrorOf("expect:\n  reacquire_within_frames: 0\n")
                .find("s.yaml:2: expect.reacquire_within_frames: cannot fail in truth mode"),
            std::string::npos);
  EXPECT_NE(ErrorOf("mode: truth\nexpect: {coasts_while_occluded: true}\n")
                .find("s.yaml:2: expect.coasts_while_occluded: cannot fail in truth mode"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("mode: vision\nexpect: {reacquire_within_frames: 0}\n"), "");
  EXPECT_EQ(ErrorOf("mode: vision\nexpect: {coasts_while_occluded: true}\n"), "");
  EXPECT_EQ(ErrorOf("expect: {coasting_error_mm_p95_below: 20}\n"), "");
}

TEST(ScenarioIoTest, DefaultsToKickoffAndTruthMode) {
  const Scenario s = ParseScenario("seed: 3\n", "k.yaml");
  EXPECT_FALSE(s.options.initial.explicit_robots);
  EXPECT_EQ(s.options.mode, Mode::kTruth);
  EXPECT_EQ(s.name, "k");
  EXPECT_TRUE(s.expect.robots_stay_inside);
  EXPECT_EQ(s.seeds, 1);
  EXPECT_TRUE(s.min_rate.empty());
  EXPECT_TRUE(s.expect_fail_with.empty());
}

TEST(ScenarioIoTest, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(SB_SOURCE_DIR "/scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    SCOPED_TRACE(f.path().string());
    EXPECT_NO_THROW(LoadScenario(f.path().string()));
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(ScenarioIoTest, FaultsAreReadAndCheckedWithTheirLine) {
  const Scenario s = ParseScenario(
      "faults:\n  drop_burst_per_s: 0.5\n  drop_burst_frames: 8\n"
      "  battery_out_s: {blue2: 3.5, yellow0: 0}\n",
      "f.yaml");
  EXPECT_EQ(s.options.faults.drop_burst_per_s, 0.5);
  EXPECT_EQ(s.options.faults.drop_burst_frames, 8);
  EXPECT_EQ(s.options.faults.battery_out_s[RobotIndex({TeamColor::kBlue, 2})], 3.5);
  EXPECT_EQ(s.options.faults.battery_out_s[RobotIndex({TeamColor::kYellow, 0})], 0.0);
  EXPECT_FALSE(s.options.faults.battery_out_s[RobotIndex({TeamColor::kYellow, 1})]);
  EXPECT_TRUE(s.options.faults.Any());
  EXPECT_FALSE(ParseScenario("seed: 1\n", "n.yaml").options.faults.Any());
  EXPECT_EQ(ErrorOf("faults: {drop_burst_per_s: 1}\n"),
            "s.yaml:1: faults.drop_burst_per_s: needs drop_burst_frames >= 1");
  EXPECT_EQ(ErrorOf("faults:\n  battery_out_s: {blue7: 1}\n"),
            "s.yaml:2: faults.battery_out_s.blue7: unknown key");
  EXPECT_NE(ErrorOf("faults: {drop_burst_per_s: -1, drop_burst_frames: 3}\n")
                .find("s.yaml:1: faults.drop_burst_per_s: must be in [0, 100]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults:\n  battery_out_s: {blue1: .nan}\n")
                .find("s.yaml:2: faults.battery_out_s.blue1: must be in"),
            std::string::npos);
}

TEST(ScenarioIoTest, TheLaterFaultsAreReadWithTheirLine) {
  const Scenario s = ParseScenario(
      "faults:\n"
      "  remove_s: {blue1: 2.5}\n"
      "  occlusions: [{at_s: 1, frames: 4}, {at_s: 2, frames: 6, rect_m: [0, 0, 0.2, 0.1]}]\n"
      "  slip_burst_per_s: 0.5\n  slip_burst_frames: 7\n  slip_fraction: 0.25\n"
      "  latency_spike_per_s: 1\n  latency_spike_frames: 3\n  latency_spike_ms: 70\n"
      "  light_step: {at_s: 4, gain: 0.5}\n"
      "  camera_bump: {at_s: 3, shift_px: [2, -1], rot_deg: 0.5}\n"
      "  color_drift: {hue_deg_per_min: 10, gain_per_min: -0.1}\n"
      "mode: vision\n"
      "expect: {coasting_frames_above: 3, coasts_while_occluded: true,\n"
      "         removed_robots_gone: true, coasting_error_mm_p95_below: 40}\n",
      "f.yaml");
  const match::Faults& f = s.options.faults;
  EXPECT_EQ(f.remove_s[RobotIndex({TeamColor::kBlue, 1})], 2.5);
  ASSERT_EQ(f.occlusions.size(), 2u);
  EXPECT_EQ(f.occlusions[0].frames, 4);
  EXPECT_FALSE(f.occlusions[0].rect_m);
  EXPECT_EQ((*f.occlusions[1].rect_m)[2], 0.2);
  EXPECT_EQ(f.slip_burst_frames, 7);
  EXPECT_EQ(f.slip_fraction, 0.25);
  EXPECT_EQ(f.latency_spike_ms, 70);
  EXPECT_EQ(f.light_step->gain, 0.5);
  EXPECT_EQ(f.camera_bump->du_px, 2.0);
  EXPECT_EQ(f.camera_bump->dv_px, -1.0);
  EXPECT_EQ(f.camera_bump->rot_deg, 0.5);
  EXPECT_EQ(f.color_drift->gain_per_min, -0.1);
  EXPECT_TRUE(f.Any());
  EXPECT_EQ(s.expect.coasting_frames_above, 3);
  EXPECT_TRUE(s.expect.coasts_while_occluded);
  EXPECT_TRUE(s.expect.removed_robots_gone);
  EXPECT_EQ(s.expect.coasting_error_mm_p95_below, 40.0);
  EXPECT_EQ(ErrorOf("faults:\n  occlusions: [{frames: 3}]\n"),
            "s.yaml:2: faults.occlusions.at_s: is missing");
  EXPECT_EQ(ErrorOf("faults:\n  light_step: {gain: 0.5, at: 1}\n"),
            "s.yaml:2: faults.light_step.at: unknown key");
  EXPECT_EQ(ErrorOf("faults: {slip_burst_per_s: 1}\n"),
            "s.yaml:1: faults.slip_burst_per_s: needs slip_burst_frames >= 1");
  EXPECT_NE(ErrorOf("faults:\n  camera_bump: {rot_deg: .inf}\n")
                .find("s.yaml:2: faults.camera_bump.rot_deg: must be in"),
            std::string::npos);
}

}  // namespace
}  // namespace sb::io
