// Plausibility warnings: a vision run whose camera the colour table and
// calibration do not cover (tilted 10 degrees) warns on stderr and in the record,
// --strict makes it exit 3; a plausible run has no "warnings" key at all.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli_fixture.h"

namespace sb {
namespace {

using Cli = clitest::CliFixture;
using nlohmann::json;

#if SB_WITH_OSMESA  // vision mode renders
// The rate as the warning prints it ("6.9").
std::string Percent(double rate) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 100.0 * rate);
  return b;
}

TEST_F(Cli, TiltedCameraWarnsInStderrAndRecordAndStrictExitsThree) {
  const std::string cfg = Write("tilt.yaml", "camera: {tilt_deg: 10}\n");
  std::string out, err;
  ASSERT_EQ(Run("match --duration 10 --config " + cfg + " --json", &out, &err), 0) << err;
  const json r = json::parse(out);
  const double found = r.at("vision").at("ball_found_rate").get<double>();
  ASSERT_LT(found, 0.90) << "the tilted camera no longer loses the ball: pick another fault";
  ASSERT_TRUE(r.contains("warnings")) << out;
  ASSERT_EQ(r.at("warnings").size(), 1u);
  const std::string w = r.at("warnings").at(0).get<std::string>();
  // The warning quotes the record's own rate, and gives a hint.
  EXPECT_NE(w.find("ball found in " + Percent(found) + " %"), std::string::npos) << w;
  EXPECT_NE(w.find("tilt"), std::string::npos) << w;
  // One line on stderr, the same text.
  EXPECT_NE(err.find("match: warning: " + w + "\n"), std::string::npos) << err;
  int lines = 0;
  for (char ch : err) lines += ch == '\n';
  EXPECT_EQ(lines, 1) << err;

  // --strict: exit 3, the record still written, the same apart from timing.
  std::string out3, err3;
  ASSERT_EQ(Run("match --duration 10 --config " + cfg + " --json --strict", &out3, &err3), 3)
      << err3;
  json r3 = json::parse(out3), r1 = r;
  r3.erase("timing");
  r1.erase("timing");
  EXPECT_EQ(r3, r1);
}

TEST_F(Cli, PlausibleVisionRunHasNoWarningsKeyAndStrictExitsZero) {
  std::string out, err;
  ASSERT_EQ(Run("match --duration 10 --json --strict", &out, &err), 0) << err;
  const json r = json::parse(out);
  EXPECT_EQ(r.at("run").at("mode"), "vision");
  EXPECT_GE(r.at("vision").at("ball_found_rate").get<double>(), 0.90);
  EXPECT_FALSE(r.contains("warnings")) << out;
  EXPECT_EQ(err.find("warning"), std::string::npos) << err;
}

TEST_F(Cli, BenchCountsWarnedMatchesMergeKeepsThemAndStrictExitsThree) {
  const std::string cfg = Write("tilt.yaml", "camera: {tilt_deg: 10}\n");
  std::string out, err;
  const std::string bench = "bench --mode vision --matches 2 --duration 4 --config " + cfg;
  ASSERT_EQ(Run(bench + " --out " + P("r.jsonl") + " --json --strict", &out, &err), 3) << err;
  EXPECT_EQ(json::parse(out).at("matches_with_warnings"), 2) << out;
  EXPECT_NE(err.find("bench: warning: 2 of 2 matches with implausible vision"), std::string::npos)
      << err;
  // Each record carries its own warning, and merge counts them again.
  std::istringstream lines(Slurp(P("r.jsonl")));
  int warned = 0;
  for (std::string line; std::getline(lines, line);) {
    warned += json::parse(line).at("warnings").size() == 1u;
  }
  EXPECT_EQ(warned, 2);
  ASSERT_EQ(Run("merge " + P("r.jsonl") + " --json", &out, &err), 0) << err;
  EXPECT_EQ(json::parse(out).at("matches_with_warnings"), 2) << out;
  // Without --strict the same bench exits 0.
  ASSERT_EQ(Run(bench + " --json", &out, &err), 0) << err;
  EXPECT_EQ(json::parse(out).at("matches_with_warnings"), 2) << out;
}
#endif

TEST_F(Cli, TruthModeNeverWarnsEvenWhenTheBallIsHidden) {
  // Truth mode's found rate is the injected faults', not a camera to question: here
  // an occluder follows the ball for 100 of the ~140 frames.
  const std::string cfg = Write("hide.yaml", "faults: {occlusions: [{at_s: 0, frames: 100}]}\n");
  std::string out, err;
  ASSERT_EQ(Run("match --mode truth --duration 5 --config " + cfg + " --json --strict", &out, &err),
            0)
      << err;
  const json r = json::parse(out);
  EXPECT_LT(r.at("vision").at("ball_found_rate").get<double>(), 0.90);
  EXPECT_FALSE(r.contains("warnings")) << out;
  std::string sum;
  ASSERT_EQ(Run("bench --mode truth --matches 2 --duration 2 --json --strict", &sum, &err), 0)
      << err;
  EXPECT_FALSE(json::parse(sum).contains("matches_with_warnings")) << sum;
}

}  // namespace
}  // namespace sb
