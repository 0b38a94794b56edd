#include "io/yaml_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/scenario_io.h"

namespace sb::io {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    LoadYamlString(text, "f.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string ScenarioError(const std::string& text) {
  try {
    ParseScenario(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlUtilTest, OneNonEmptyDocumentWithoutDuplicateKeys) {
  EXPECT_EQ(ErrorOf("a: 1\nb: {c: 2}\n"), "");
  EXPECT_EQ(ErrorOf(""), "f.yaml: empty document");
  EXPECT_EQ(ErrorOf("# only a comment\n"), "f.yaml: empty document");
  EXPECT_EQ(ErrorOf("~\n"), "f.yaml: empty document");
  EXPECT_EQ(ErrorOf("a: 1\n---\na: 2\n").rfind("f.yaml:2: a second YAML document", 0), 0u)
      << ErrorOf("a: 1\n---\na: 2\n");
  EXPECT_EQ(ErrorOf("a: 1\nb: 2\na: 3\n"), "f.yaml:3: a: duplicate key");
  // Nested, and inside a list.
  EXPECT_EQ(ErrorOf("a:\n  b: 1\n  b: 2\n"), "f.yaml:3: b: duplicate key");
  EXPECT_EQ(ErrorOf("l:\n  - {x: 1, x: 2}\n"), "f.yaml:2: x: duplicate key");
}

TEST(YamlUtilTest, AnAliasBombIsRefusedByItsNodeCount) {
  // Ten levels of ten references each: 10^10 nodes when walked, a few hundred bytes.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < 10; ++k) {
    const std::string prev = "*l" + std::to_string(k - 1);
    text += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + prev;
    text += "]\n";
  }
  EXPECT_NE(ErrorOf(text).find("more than 1000000 YAML nodes"), std::string::npos) << ErrorOf(text);
  // A few aliases are fine.
  EXPECT_EQ(ErrorOf("a: &a [1, 2]\nb: *a\n"), "");
}

TEST(YamlUtilTest, DeepNestingIsASyntaxError) {
  const std::string e = ErrorOf("a: " + std::string(50000, '['));
  EXPECT_NE(e.find("f.yaml:1: YAML syntax error"), std::string::npos) << e;
}

TEST(YamlUtilTest, AKeyThatIsNotANameIsRefused) {
  const std::string e = ScenarioError("? [1, 2]\n: 3\n");
  EXPECT_NE(e.find("s.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("a key must be a plain name"), std::string::npos) << e;
}

TEST(YamlUtilTest, FilesAreBoundedAndNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "sb_yaml_util_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string big = (dir / "big.yaml").string();
  {
    std::ofstream out(big);
    out << "a: '" << std::string(kMaxYamlBytes, 'x') << "'\n";
  }
  try {
    LoadYamlFile(big);
    FAIL() << "a file over the cap was read";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              big + ": larger than 16777216 bytes, the limit for this input");
  }
  try {
    LoadYamlFile(dir.string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, not a file");
  }
  std::filesystem::remove_all(dir);
}

TEST(YamlUtilTest, ImpossiblePlacementsAreRefusedWithTheirLine) {
  const std::string head = "duration_s: 2\nrobots:\n";
  EXPECT_EQ(ScenarioError(head + "  - {robot: yellow0, pose: [0, 0, 0]}\n"
                                 "  - {robot: yellow1, pose: [0.07, 0, 0]}\n"),
            "s.yaml:4: robots: yellow1 overlaps yellow0");
  // 7.5 cm apart face to face is touching, not overlapping.
  EXPECT_EQ(ScenarioError(head + "  - {robot: yellow0, pose: [0, 0, 0]}\n"
                                 "  - {robot: yellow1, pose: [0.076, 0, 0]}\n"),
            "");
  // The centre 3 cm from the right wall (x = 0.75, beside the goal): inside the wall.
  EXPECT_NE(ScenarioError(head + "  - {robot: blue0, pose: [0.72, 0.4, 0]}\n")
                .find("s.yaml:3: robots: blue0 is outside the pitch or inside a wall"),
            std::string::npos);
  // An inactive robot may sit anywhere (it is off the pitch).
  EXPECT_EQ(ScenarioError(head + "  - {robot: blue0, pose: [3, 3, 0], active: false}\n"), "");
  EXPECT_EQ(ScenarioError("ball: {pos: [0, 0], vel: [10.5, 0]}\n"),
            "s.yaml:1: ball.vel: faster than 10 m/s");
  EXPECT_EQ(ScenarioError("ball: {pos: [0, 0], vel: [9.9, 0]}\n"), "");
  EXPECT_NE(ScenarioError("ball: {pos: [0, 0.645]}\n").find("s.yaml:1: ball.pos"),
            std::string::npos);
}

TEST(YamlUtilTest, AScenarioNameIsAPlainFileName) {
  EXPECT_EQ(ScenarioError("name: ok_name-1.2\n"), "");
  for (const char* bad : {"../up", "a/b", "/abs", ".hidden", "''"}) {
    EXPECT_NE(ScenarioError(std::string("name: ") + bad + "\n").find("s.yaml:1: name:"),
              std::string::npos)
        << bad;
  }
}

}  // namespace
}  // namespace sb::io
