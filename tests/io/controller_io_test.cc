#include "io/controller_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "controller/motion.h"
#include "io/files.h"

namespace sb::io {
namespace {

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(ControllerIoTest, RoundTripsGainsAndFindsTheRuleBaseBesideTheFile) {
  ControllerFile f;
  f.kind = match::ControllerKind::kFuzzy;
  f.settings.gains.k_d = 1.0 / 3.0;  // needs every digit to come back exactly
  f.settings.gains.k_a_turn = 0.35;
  f.settings.gains.near_band_cm = 0.125;
  f.settings.arrival.radius_cm = 2.0 / 3.0;
  f.settings.arrival.heading_tol_deg = 2.5;
  f.fll_path = "sb_ctl_rules.fll";
  std::ofstream(Temp("sb_ctl_rules.fll")) << controller::EmbeddedFll();
  WriteFileAtomic(Temp("sb_ctl.yaml"), ControllerFileYaml(f, "tuned\nbudget 10"));
  const ControllerFile back = LoadControllerFile(Temp("sb_ctl.yaml"));
  EXPECT_EQ(back.kind, match::ControllerKind::kFuzzy);
  EXPECT_EQ(back.settings.gains.k_d, 1.0 / 3.0);
  EXPECT_EQ(back.settings.gains.k_a_turn, 0.35);
  EXPECT_EQ(back.settings.gains.near_band_cm, 0.125);
  EXPECT_EQ(back.settings.arrival.radius_cm, 2.0 / 3.0);
  EXPECT_EQ(back.settings.arrival.heading_tol_deg, 2.5);
  EXPECT_EQ(back.settings.arrival.rule, controller::ArrivalRule::kTask);
  ASSERT_TRUE(back.settings.rules.has_value());
  EXPECT_EQ(back.settings.rules->text, controller::EmbeddedFll());
  std::filesystem::remove(Temp("sb_ctl.yaml"));
  std::filesystem::remove(Temp("sb_ctl_rules.fll"));
}

TEST(ControllerIoTest, BadFilesNameFileLineAndKey) {
  auto error = [](const std::string& text) {
    WriteFileAtomic(Temp("sb_ctl_bad.yaml"), text);
    try {
      LoadControllerFile(Temp("sb_ctl_bad.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("gains: {k_d: 1}\n").find("controller: is missing"), std::string::npos);
  EXPECT_NE(error("controller: pid\n").find(":1: controller: 'pid' is not fuzzy | proportional"),
            std::string::npos);
  EXPECT_NE(error("controller: fuzzy\ngains: {kd: 1}\n").find(":2: gains.kd: unknown key"),
            std::string::npos);
  EXPECT_NE(error("controller: proportional\nfll: x.fll\n").find("only a fuzzy controller"),
            std::string::npos);
  EXPECT_NE(error("controller: fuzzy\nfll: missing.fll\n").find("missing.fll: cannot open file"),
            std::string::npos);
  EXPECT_NE(
      error("controller: fuzzy\narrival: {radius_cm: 0}\n").find(":2: arrival: Arrival.radius_cm"),
      std::string::npos);
  EXPECT_NE(
      error("controller: fuzzy\narrival: {rule: own}\n").find("'own' is not task | controller"),
      std::string::npos);
  std::filesystem::remove(Temp("sb_ctl_bad.yaml"));
}

}  // namespace
}  // namespace sb::io
