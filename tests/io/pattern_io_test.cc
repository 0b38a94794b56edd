#include "io/pattern_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/yaml_util.h"

namespace sb::io {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("sb_pat_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadPattern(Write("bad.yaml", text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kHead =
    "name: t\n"
    "team: {shape: rect, size_m: [0.03, 0.03], offset_m: [-0.0175, 0]}\n"
    "ids:\n";

TEST(PatternIo, ShippedPatternsLoadAndTheDefaultFileIsTheBuiltIn) {
  const std::string dir = std::string(SB_SOURCE_DIR) + "/config/patterns/";
  EXPECT_EQ(LoadPattern(dir + "default.yaml"), RobotPattern{});
  int n = 0;
  for (const char* f : {"side_by_side.yaml", "circles.yaml", "stripes.yaml"}) {
    const RobotPattern p = LoadPattern(dir + f);
    EXPECT_NE(p, RobotPattern{}) << f;
    // Written and read back: equal.
    EXPECT_EQ(LoadPattern(Write(std::string("rt_") + f, PatternToYaml(p))), p) << f;
    ++n;
  }
  EXPECT_EQ(n, 3);
  const RobotPattern c = LoadPattern(dir + "circles.yaml");
  EXPECT_EQ(c.team.kind, ShapeKind::kCircle);
  EXPECT_EQ(c.ids[2].size(), 2u);
  EXPECT_EQ(c.ids[2][1].color, "sky_blue");
}

TEST(PatternIo, RefusalsNameFileLineAndField) {
  // Two ids with the same shapes: both ids named, at the ids' line.
  const std::string same = ErrorOf(kHead +
                                   "  0: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, "
                                   "0], color: red}]\n"
                                   "  1: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, "
                                   "0], color: green}]\n"
                                   "  2: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, "
                                   "0], color: red}]\n");
  EXPECT_NE(
      same.find("bad.yaml:4: pattern t: ids: ids 0 and 2 cannot be told apart: both have the same"),
      std::string::npos)
      << same;
  const std::string off = ErrorOf(kHead +
                                  "  0: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, "
                                  "0], color: red}]\n"
                                  "  1: [{shape: circle, diameter_m: 0.03, offset_m: [0.03, 0], "
                                  "color: green}]\n"
                                  "  2: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, "
                                  "0], color: cyan}]\n");
  EXPECT_NE(off.find("bad.yaml:5: pattern t: ids.1[0]: leaves the robot top"), std::string::npos)
      << off;
  EXPECT_NE(ErrorOf(kHead + "  0: [{shape: star, offset_m: [0, 0], color: red}]\n")
                .find("ids.0[0].shape: 'star' is not rect | circle"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "  0: []\n  1: []\n").find("ids.2: is missing"), std::string::npos);
  const std::string unknown = ErrorOf(PatternToYaml(RobotPattern{}) + "colour: red\n");
  EXPECT_NE(unknown.find("bad.yaml:9: colour: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(ErrorOf(kHead + "  0: [{shape: rect, size_m: [0.03, 0.03], offset_m: [0.0175, 0]}]\n")
                .find("ids.0[0].color: is missing"),
            std::string::npos);
}

}  // namespace
}  // namespace sb::io
