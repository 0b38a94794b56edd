#include "io/rules_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/files.h"

namespace sb::io {
namespace {

TEST(RulesIoTest, ReadsTheTextAndTellsFisByExtension) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string fll = (dir / "sb_rules.fll").string(), fis = (dir / "sb_rules.FIS").string();
  std::ofstream(fll) << "Engine: x\n";
  std::ofstream(fis) << "[System]\n";
  const controller::RuleBase a = LoadRuleBase(fll), b = LoadRuleBase(fis);
  EXPECT_EQ(a.text, "Engine: x\n");
  EXPECT_FALSE(a.fis);
  EXPECT_TRUE(b.fis);
  EXPECT_NE(a.source.find(fll), std::string::npos);
  std::filesystem::remove(fll);
  std::filesystem::remove(fis);
}

TEST(RulesIoTest, MissingFileOrDirectoryIsRefusedByName) {
  try {
    LoadRuleBase("/nonexistent/dir/rules.fll");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/rules.fll: cannot open file");
  }
  EXPECT_THROW(LoadRuleBase(std::filesystem::temp_directory_path().string()), ConfigError);
}

}  // namespace
}  // namespace sb::io
