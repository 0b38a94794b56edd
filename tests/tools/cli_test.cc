// The CLI end to end: what each command writes, and how it refuses bad input
// (a clear message naming the file/line/key, exit code 2, no half-written files).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_fixture.h"
#include "tests/csv_table.h"

namespace sb {
namespace {

using Cli = clitest::CliFixture;
using nlohmann::json;

TEST_F(Cli, SimDemoIsDeterministicJson) {
  std::string out1, out2, err;
  ASSERT_EQ(Run("sim --seed 5 --duration 20 --json", &out1, &err), 0) << err;
  ASSERT_EQ(Run("sim --seed 5 --duration 20 --json", &out2, &err), 0) << err;
  const json a = json::parse(out1), b = json::parse(out2);
  EXPECT_EQ(a.at("ticks"), 20000);
  EXPECT_EQ(a.at("final_hash"), b.at("final_hash"));
}

#if SB_WITH_OSMESA  // rendering needs the camera
TEST_F(Cli, RenderWritesFrameAndTruthThatAgree) {
  std::string out, err;
  ASSERT_EQ(
      Run("render --seed 3 --time 2 --out " + P("f.png") + " --truth " + P("t.json"), &out, &err),
      0)
      << err;
  const cv::Mat img = cv::imread(P("f.png"));
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  const json t = json::parse(Slurp(P("t.json")));
  const double u = t.at("ball").at("u"), v = t.at("ball").at("v");
  ASSERT_TRUE(u > 2 && u < 637 && v > 2 && v < 477);
  // The ball's pixel is orange (R high, B low) in the written frame.
  const cv::Vec3b px = img.at<cv::Vec3b>(static_cast<int>(v + 0.5), static_cast<int>(u + 0.5));
  EXPECT_GT(px[2], 150);
  EXPECT_LT(px[0], 90);
  EXPECT_EQ(t.at("robots").size(), 6u);
  EXPECT_EQ(FileCount(), 2);  // nothing else (no temporaries)
}

// render --time S is the frame of the real match at S, after half time (150 s of a 300 s
// match) too: the same ball as the match's log row of that capture tick.
TEST_F(Cli, RenderTimeIsTheMatchsFrameAtThatTimeAfterHalfTimeToo) {
  std::string out, err;
  ASSERT_EQ(
      Run("render --seed 3 --time 170 --out " + P("f.png") + " --truth " + P("t.json"), &out, &err),
      0)
      << err;
  ASSERT_EQ(Run("match --seed 3 --mode truth --log " + P("log.csv"), &out, &err), 0) << err;
  const json t = json::parse(Slurp(P("t.json")));
  const double time_s = t.at("time_s");
  EXPECT_GT(time_s, 169.9);
  std::istringstream log(Slurp(P("log.csv")));
  std::string line;
  std::getline(log, line);  // header: time_s,ball_x,ball_y,...
  bool found = false;
  while (std::getline(log, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',') && v.size() < 3) v.push_back(std::atof(cell.c_str()));
    if (std::abs(v[0] - time_s) > 1e-4) continue;
    found = true;
    EXPECT_NEAR(v[1], t.at("ball").at("x").get<double>(), 2e-6);
    EXPECT_NEAR(v[2], t.at("ball").at("y").get<double>(), 2e-6);
  }
  EXPECT_TRUE(found) << "no log row at " << time_s << " s";
}

TEST_F(Cli, RenderRefusesUnknownCameraKeyNamingFileAndLine) {
  const std::string cam = Write("cam.yaml", "fov_y_deg: 40\nzoom: 2\n");
  std::string out, err;
  EXPECT_EQ(Run("render --camera " + cam + " --out " + P("f.png"), &out, &err), 2);
  EXPECT_NE(err.find("cam.yaml:2"), std::string::npos) << err;
  EXPECT_NE(err.find("zoom"), std::string::npos) << err;
  EXPECT_EQ(FileCount(), 1);  // only cam.yaml: no frame, no temporary
}

TEST_F(Cli, RenderRefusesBadCameraValue) {
  const std::string cam = Write("cam.yaml", "fov_y_deg: 400\n");
  std::string out, err;
  EXPECT_EQ(Run("render --camera " + cam + " --out " + P("f.png"), &out, &err), 2);
  EXPECT_NE(err.find("fov_y_deg"), std::string::npos) << err;
}

#endif

TEST_F(Cli, RenderIntoMissingFolderFailsCleanly) {
  std::string out, err;
  EXPECT_NE(Run("render --out " + P("no/such/dir/f.png"), &out, &err), 0);
  EXPECT_FALSE(err.empty());
  EXPECT_EQ(FileCount(), 0);
}

#if SB_WITH_OSMESA
TEST_F(Cli, RenderStartsFromAScenarioPlacement) {
  const std::string sc = Write("s.yaml",
                               "ball: {pos: [0.25, -0.15], vel: [0, 0]}\n"
                               "robots:\n  - {robot: blue2, pose: [-0.3, 0.2, 90]}\n");
  std::string out, err;
  ASSERT_EQ(Run("render --scenario " + sc + " --out " + P("f.png") + " --truth " + P("t.json"),
                &out, &err),
            0)
      << err;
  const json t = json::parse(Slurp(P("t.json")));
  EXPECT_DOUBLE_EQ(t.at("ball").at("x").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(t.at("ball").at("y").get<double>(), -0.15);
  const json& blue2 = t.at("robots").at(5);
  EXPECT_EQ(blue2.at("team"), "blue");
  EXPECT_EQ(blue2.at("id"), 2);
  EXPECT_NEAR(blue2.at("theta").get<double>(), 1.5707963267948966,
              1e-9);  // scenario angles are degrees
}

// The camera description of a --camera file and of a scenario's camera: block is one:
// the same keys give the same frame, byte for byte (and not the default camera's).
TEST_F(Cli, RenderTakesTheSameCameraFromAFileAndAScenarioBlock) {
  const std::string keys = "tilt_deg: 6\nfov_y_deg: 44\nk1: -0.05\npalette: {ball: [0, 200, 0]}\n";
  const std::string cam = Write("cam.yaml", keys);
  const std::string sc = Write("s.yaml",
                               "camera: {tilt_deg: 6, fov_y_deg: 44, k1: -0.05, "
                               "palette: {ball: [0, 200, 0]}}\n");
  std::string out, err;
  ASSERT_EQ(Run("render --camera " + cam + " --out " + P("a.png"), &out, &err), 0) << err;
  ASSERT_EQ(Run("render --scenario " + sc + " --out " + P("b.png"), &out, &err), 0) << err;
  ASSERT_EQ(Run("render --out " + P("c.png"), &out, &err), 0) << err;
  EXPECT_EQ(Slurp(P("a.png")), Slurp(P("b.png")));
  EXPECT_NE(Slurp(P("a.png")), Slurp(P("c.png")));
  // The old form is refused with the new one, and nothing is written.
  const std::string old = Write("old.yaml", "model:\n  fov_y_deg: 44\n");
  EXPECT_EQ(Run("render --camera " + old + " --out " + P("d.png"), &out, &err), 2);
  EXPECT_NE(err.find("old.yaml:2: model: is no longer a block: write its keys"), std::string::npos)
      << err;
  EXPECT_NE(err.find("'fov_y_deg: 44', not 'model: {fov_y_deg: 44}'"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(P("d.png")));
}

TEST_F(Cli, RenderRefusesAScenarioWithAnUnknownKey) {
  const std::string sc = Write("s.yaml", "duration_s: 5\nbal: {pos: [0, 0]}\n");
  std::string out, err;
  EXPECT_EQ(Run("render --scenario " + sc + " --out " + P("f.png"), &out, &err), 2);
  EXPECT_NE(err.find("s.yaml:2"), std::string::npos) << err;
  EXPECT_NE(err.find("bal"), std::string::npos) << err;
  EXPECT_EQ(FileCount(), 1);
}

#endif

// One camera description for match --camera, bench --camera and a config's camera:
// block: the same keys give the same run.camera; --camera wins over the block key by key.
TEST_F(Cli, MatchAndBenchTakeTheSameCameraAsAConfigBlock) {
  const std::string cam = Write(
      "cam.yaml", "noise_sigma: 3\ntilt_deg: 4\nfov_y_deg: 42\npalette: {teal: [0, 128, 128]}\n");
  const std::string cfg = Write("m.yaml",
                                "camera:\n  noise_sigma: 3\n  tilt_deg: 4\n"
                                "  fov_y_deg: 42\n  palette: {teal: [0, 128, 128]}\n");
  const std::string run = "--mode truth --duration 0.2 ";
  std::string out, err;
  ASSERT_EQ(Run("match " + run + "--json --camera " + cam, &out, &err), 0) << err;
  const json by_file = json::parse(out).at("run").at("camera");
  ASSERT_EQ(Run("match " + run + "--json --config " + cfg, &out, &err), 0) << err;
  EXPECT_EQ(json::parse(out).at("run").at("camera"), by_file);
  ASSERT_EQ(
      Run("bench " + run + "--matches 1 --out " + P("b.jsonl") + " --camera " + cam, &out, &err), 0)
      << err;
  EXPECT_EQ(json::parse(Slurp(P("b.jsonl"))).at("run").at("camera"), by_file);
  // The file's values, the unset keys null or absent.
  EXPECT_EQ(by_file.at("noise_sigma"), 3.0);
  EXPECT_EQ(by_file.at("tilt_deg"), 4.0);
  EXPECT_EQ(by_file.at("fov_y_deg"), 42.0);
  EXPECT_TRUE(by_file.at("vignetting").is_null());
  EXPECT_FALSE(by_file.contains("k2"));
  EXPECT_EQ(by_file.at("palette"), json::parse(R"([{"name": "teal", "rgb": [0, 128, 128]}])"));
  // Both: the file's keys win, the block's others stay.
  const std::string over = Write("over.yaml", "noise_sigma: 5\n");
  ASSERT_EQ(Run("match " + run + "--json --config " + cfg + " --camera " + over, &out, &err), 0)
      << err;
  const json both = json::parse(out).at("run").at("camera");
  EXPECT_EQ(both.at("noise_sigma"), 5.0);
  EXPECT_EQ(both.at("tilt_deg"), 4.0);
  EXPECT_EQ(both.at("fov_y_deg"), 42.0);
}

TEST_F(Cli, MatchTakesTheLastOfARepeatedOption) {
  // The bootstrap passes defaults that a user's extra arguments override.
  std::string out, err;
  ASSERT_EQ(Run("match --mode truth --duration 1 --seed 2 --seed 3 --json", &out, &err), 0) << err;
  EXPECT_EQ(json::parse(out).at("seed"), 3);
}

TEST_F(Cli, VersionPrintsTheProjectVersionAndExitsZero) {
  std::string out, err;
  EXPECT_EQ(Run("--version", &out, &err), 0) << err;
  EXPECT_TRUE(std::regex_match(out, std::regex("soccerbench [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << out;
}

TEST_F(Cli, UnknownSubcommandOrOptionIsAUsageError) {
  std::string out, err;
  EXPECT_NE(Run("fly", &out, &err), 0);
  EXPECT_NE(Run("sim --warp 9", &out, &err), 0);
  EXPECT_NE(err.find("warp"), std::string::npos) << err;
}

// scenario --list: what a file sets up and checks, from the file, without playing it (a
// 600 s scenario lists at once; the README's table is made from this).
TEST_F(Cli, ScenarioListDescribesWithoutPlaying) {
  const std::string f =
      Write("long.yaml",
            "description: a long one\nseed: 3\nseeds: 7\nduration_s: 600\nmode: truth\n"
            "expect: {goal_within_s: 500, no_goal_against: yellow}\n"
            "expect_fail_with: {proportional: [goal_within_s]}\n");
  std::string out, err;
  ASSERT_EQ(Run("scenario --list --json " + f, &out, &err), 0) << err;
  const json j = json::parse(out).at(0);
  EXPECT_EQ(j.at("scenario"), "long");
  EXPECT_EQ(j.at("description"), "a long one");
  EXPECT_EQ(j.at("seeds"), 7);
  EXPECT_DOUBLE_EQ(j.at("duration_s").get<double>(), 600.0);
  EXPECT_EQ(j.at("checks"),
            json::parse(R"(["goal_within_s", "no_goal_against", "robots_stay_inside"])"));
  EXPECT_EQ(j.at("expect_fail_with"), json::parse(R"(["proportional"])"));
  EXPECT_FALSE(j.contains("runs"));  // nothing was played
  ASSERT_EQ(Run("scenario --list " + f, &out, &err), 0) << err;
  EXPECT_EQ(out.rfind("| `long` | a long one | truth | 7 | 600 s |", 0), 0u) << out;
  // A bad file is still refused, and --list does not combine with options that play.
  EXPECT_EQ(Run("scenario --list " + Write("bad.yaml", "seeds: 0\n"), &out, &err), 2);
  EXPECT_EQ(Run("scenario --list --seeds 3 " + f, &out, &err), 2);
}

// scenario over seeds: per check successes/N, rate and Wilson interval; seed 0 is the
// file's seed:, --seeds overrides seeds:; exit 0 only when exactly the checks
// expect_fail_with names fail.
TEST_F(Cli, ScenarioCountsEachCheckOverTheSeeds) {
  // No referee, a robot standing still: nobody scores, so goal_within_s fails in every seed.
  const std::string base =
      "seed: 41\nduration_s: 0.5\nreferee: {enabled: false}\nseeds: 3\n"
      "robots:\n  - {robot: yellow1, pose: [-0.3, 0, 0]}\n"
      "expect: {goal_within_s: 0.4, no_goal: true}\n";
  const std::string plain = Write("plain.yaml", base);
  std::string out, err;
  ASSERT_EQ(Run("scenario " + plain + " --json --check-invariants", &out, &err), 1) << err;
  const json j = json::parse(out).at(0);
  EXPECT_EQ(j.at("seeds"), 3);
  EXPECT_FALSE(j.at("passed").get<bool>());
  ASSERT_EQ(j.at("runs").size(), 3u);
  EXPECT_EQ(j.at("runs").at(0).at("seed"), 41);  // seed 0 is the file's seed
  EXPECT_NE(j.at("runs").at(1).at("seed"), 41);
  const json& goal = j.at("checks").at(0);
  EXPECT_EQ(goal.at("check"), "goal_within_s");
  EXPECT_EQ(goal.at("successes"), 0);
  EXPECT_EQ(goal.at("failed_seeds").size(), 3u);
  const json& none = j.at("checks").at(1);
  EXPECT_EQ(none.at("check"), "no_goal");
  EXPECT_EQ(none.at("successes"), 3);
  EXPECT_DOUBLE_EQ(none.at("rate").get<double>(), 1.0);
  EXPECT_NEAR(none.at("wilson95").at(0).get<double>(),
              3.0 / (3.0 + 1.959963984540054 * 1.959963984540054), 1e-9);
  EXPECT_EQ(j.at("invariants").at("violations"), 0);
  // --seeds overrides seeds:.
  ASSERT_EQ(Run("scenario " + plain + " --seeds 2 --json", &out, &err), 1) << err;
  EXPECT_EQ(json::parse(out).at(0).at("runs").size(), 2u);
  // Exactly the named check fails: an expected failure, exit 0.
  const std::string xfail =
      Write("xfail.yaml", base + "expect_fail_with: {fuzzy: [goal_within_s]}\n");
  ASSERT_EQ(Run("scenario " + xfail, &out, &err), 0) << out << err;
  EXPECT_NE(out.find("XFAIL  xfail [fuzzy, truth, 3 seeds]"), std::string::npos) << out;
  EXPECT_NE(out.find("xfail goal_within_s: 0/3 seeds"), std::string::npos) << out;
  // ... but not with the other controller, and not when a named check passes.
  EXPECT_EQ(Run("scenario " + xfail + " --controller proportional", &out, &err), 1) << out;
  const std::string both =
      Write("both.yaml", base + "expect_fail_with: {fuzzy: [goal_within_s, no_goal]}\n");
  ASSERT_EQ(Run("scenario " + both, &out, &err), 1) << out << err;
  EXPECT_NE(out.find("XPASS no_goal: 3/3 seeds"), std::string::npos) << out;
}

// Bad seeds, rates and expected failures: one line naming file:line:key, exit 2.
TEST_F(Cli, ScenarioRefusesBadSeedsRatesAndCheckNames) {
  const std::string head = "duration_s: 1\nexpect: {no_goal: true}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"seeds: 0\n", "s.yaml:3: seeds: must be in [1, 10000]"},
      {"seeds: 50\nmin_rate: {no_goal: 1.5}\n", "s.yaml:4: min_rate.no_goal: must be in (0, 1]"},
      {"seeds: 50\nmin_rate: {no_gaol: 0.5}\n",
       "s.yaml:4: min_rate.no_gaol: 'no_gaol' is not a check of this scenario"},
      {"seeds: 5\nmin_rate: {no_goal: 0.9}\n",
       "s.yaml:4: min_rate.no_goal: cannot pass with seeds: 5"},
      {"expect_fail_with: {proportional: [goal_within_s]}\n",
       "s.yaml:3: expect_fail_with.proportional: 'goal_within_s' is not a check of this "
       "scenario (its checks: no_goal)"},
      {"expect_fail_with: [proportional]\n", "s.yaml:3: expect_fail_with: expected {controller:"},
      {"expect_fail_win: {fuzzy: [no_goal]}\n", "s.yaml:3: expect_fail_win: unknown key"},
  };
  for (const auto& [tail, want] : cases) {
    const std::string f = Write("s.yaml", head + tail);
    std::string out, err;
    EXPECT_EQ(Run("scenario " + f, &out, &err), 2) << tail;
    EXPECT_NE(err.find(want), std::string::npos) << tail << " -> " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(out, "");
  }
  // --seeds must still let each min_rate pass.
  const std::string f = Write("r.yaml", head + "seeds: 40\nmin_rate: {no_goal: 0.9}\n");
  std::string out, err;
  EXPECT_EQ(Run("scenario " + f + " --seeds 10", &out, &err), 2);
  EXPECT_NE(err.find("--seeds 10: "), std::string::npos) << err;
  EXPECT_NE(Run("scenario " + f + " --seeds 0", &out, &err), 0);
  EXPECT_NE(err.find("--seeds"), std::string::npos) << err;
}

// merge with matches missing: exit 1 and no summary; --partial: exit 0, a summary that
// says "partial" and how many are missing. A complete merge is not partial.
TEST_F(Cli, MergeWithMissingMatchesExitsOneUnlessPartial) {
  std::string out, err;
  const std::string args = "bench --matches 4 --duration 1 --seed 3 --out ";
  ASSERT_EQ(Run(args + P("s0.jsonl") + " --shard 0/2", &out, &err), 0) << err;
  ASSERT_EQ(Run(args + P("s1.jsonl") + " --shard 1/2", &out, &err), 0) << err;
  EXPECT_EQ(Run("merge " + P("s0.jsonl") + " --json", &out, &err), 1);
  EXPECT_EQ(out, "");
  EXPECT_NE(err.find("merge: 2 of the run's matches are missing (first: 2)"), std::string::npos)
      << err;
  ASSERT_EQ(Run("merge " + P("s0.jsonl") + " --json --partial", &out, &err), 0) << err;
  const json half = json::parse(out);
  EXPECT_EQ(half.at("partial"), true);
  EXPECT_EQ(half.at("missing"), 2);
  EXPECT_EQ(half.at("matches"), 2);
  ASSERT_EQ(Run("merge " + P("s0.jsonl") + " --partial", &out, &err), 0) << err;
  EXPECT_NE(out.find("2 matches of 1 s, truth mode (partial: 2 of the run's matches missing)"),
            std::string::npos)
      << out;
  ASSERT_EQ(Run("merge " + P("s0.jsonl") + " " + P("s1.jsonl") + " --json", &out, &err), 0) << err;
  const json all = json::parse(out);
  EXPECT_EQ(all.at("partial"), false);
  EXPECT_EQ(all.at("missing"), 0);
  // 4 matches: no interval, "n too small", in the JSON and the text.
  EXPECT_TRUE(all.at("home").at("goals_per_match").at("ci95").is_null());
  EXPECT_EQ(all.at("home").at("goals_per_match").at("ci_note"), "n too small");
  ASSERT_EQ(Run("merge " + P("s0.jsonl") + " " + P("s1.jsonl"), &out, &err), 0) << err;
  EXPECT_NE(out.find("(n too small)"), std::string::npos) << out;
  EXPECT_EQ(out.find('{'), std::string::npos) << out;
}

// The help says what the commands do: tune's --controller is required with no default,
// bench --plot names both the sweep and the posture drill.
TEST_F(Cli, HelpTextsAgreeWithTheCommands) {
  std::string out, err;
  ASSERT_EQ(Run("tune --help", &out, &err), 0) << err;
  const auto line = [&](const std::string& opt) {
    const auto at = out.find(opt);
    // The option's entry: up to the next option (its help may wrap).
    return at == std::string::npos ? std::string() : out.substr(at, out.find("\n  -", at) - at);
  };
  const std::string controller = line("--controller");
  EXPECT_NE(controller.find("REQUIRED"), std::string::npos) << out;
  EXPECT_EQ(controller.find("default"), std::string::npos) << controller;
  ASSERT_EQ(Run("bench --help", &out, &err), 0) << err;
  EXPECT_NE(out.find("--drill posture, the"), std::string::npos) << out;
}

int VideoFrames(const std::string& path) {
  cv::VideoCapture in(path, cv::CAP_FFMPEG);
  int n = 0;
  for (cv::Mat f; in.read(f);) ++n;
  return n;
}

// --record-range goals: the match is played, its goals found, and the video holds
// the frames of the 20 s around the first two (the log's rows in those windows).
TEST_F(Cli, RecordRangeGoalsRecordsAroundTheFirstTwoGoals) {
  std::string out, err;
  ASSERT_EQ(Run("match --mode truth --seed 1 --duration 60 --json --log " + P("log.csv") +
                    " --record " + P("m.avi") + " --record-range goals",
                &out, &err),
            0)
      << err;
  const json r = json::parse(out);
  ASSERT_GE(r.at("goals").size(), 2u) << "seed 1 scores twice in its first 60 s";
  const double g1 = r["goals"][0]["time_s"], g2 = r["goals"][1]["time_s"];
  // The windows by the documented rule, from the record's own goals.
  std::vector<std::pair<double, double>> windows;
  auto inside = [](double t0, double len) {
    t0 = std::clamp(t0, 0.0, 60.0 - len);
    return std::pair<double, double>{t0, t0 + len};
  };
  if (g2 - g1 <= 14.0) {
    windows = {inside(0.5 * (g1 + g2) - 10.0, 20.0)};
  } else {
    windows = {inside(g1 - 8.0, 10.0), inside(g2 - 8.0, 10.0)};
  }
  int expected = 0;
  for (const auto& row : testing::ReadCsv(P("log.csv"))) {
    const double t = testing::Num(row, "time_s");
    for (const auto& [a, b] : windows) expected += t >= a && t <= b;
  }
  EXPECT_GT(expected, 500);
  EXPECT_EQ(VideoFrames(P("m.avi")), expected);
  EXPECT_NE(err.find("--record-range goals: recording"), std::string::npos) << err;
  // The record is the same as without the video (apart from timing).
  std::string plain;
  ASSERT_EQ(Run("match --mode truth --seed 1 --duration 60 --json", &plain, &err), 0) << err;
  json a = r, b = json::parse(plain);
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a, b);
  // No goal: says so and records the first 20 s.
  ASSERT_EQ(Run("match --mode truth --seed 1 --duration 3 --record " + P("n.avi") +
                    " --record-range goals --log " + P("n.csv"),
                &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("no goal"), std::string::npos) << err;
  EXPECT_EQ(VideoFrames(P("n.avi")), static_cast<int>(testing::ReadCsv(P("n.csv")).size()));
}

}  // namespace
}  // namespace sb
