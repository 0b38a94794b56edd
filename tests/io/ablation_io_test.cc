// Ablation designs: cells from factors, test-team and config-path factors, refusals.
#include "io/ablation_io.h"

#include <gtest/gtest.h>

#include "tests/temp_dir_fixture.h"

namespace sb::io {
namespace {

using match::ControllerKind;

class AblationIoTest : public testing_util::TempDirFixture {
 protected:
  // The refusal's message ("" when the design loads).
  std::string ErrorOf(const std::string& text, const AblationOverrides& o = {}) {
    try {
      LoadAblationDesign(Write("d.yaml", text), o);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(AblationIoTest, FullFactorialCellsCarryEveryFactorAndKeepTheReference) {
  const std::string path = Write("d.yaml", R"(
matches: 6
duration_s: 20
test: {controller: fuzzy}
reference: {controller: proportional}
factors:
  motion: [fuzzy, proportional]
  arrival_cm: [1.7, 1.0]
  camera.noise_sigma: [0, 4]
  predictor: [kalman, gh]
)");
  const AblationDesign d = LoadAblationDesign(path);
  ASSERT_EQ(d.cells.size(), 16u);
  EXPECT_TRUE(d.full_factorial);
  EXPECT_EQ(d.matches, 6);
  std::set<std::vector<int>> seen;
  for (const AblationCell& c : d.cells) {
    seen.insert(c.levels);
    const match::MatchOptions& o = c.options;
    EXPECT_EQ(o.yellow_controller,
              c.levels[0] == 0 ? ControllerKind::kFuzzy : ControllerKind::kProportional);
    EXPECT_EQ(o.settings[0].arrival.radius_cm, c.levels[1] == 0 ? 1.7 : 1.0);
    ASSERT_TRUE(o.camera.noise_sigma.has_value());
    EXPECT_EQ(*o.camera.noise_sigma, c.levels[2] == 0 ? 0.0 : 4.0);
    EXPECT_EQ(o.predictor,
              c.levels[3] == 0 ? predict::PredictorKind::kKalman : predict::PredictorKind::kGh);
    // The reference is the same in every cell: blue, proportional, default arrival.
    EXPECT_EQ(o.blue_controller, ControllerKind::kProportional);
    EXPECT_EQ(o.settings[1].arrival.radius_cm, controller::Arrival{}.radius_cm);
    EXPECT_EQ(o.duration_s, 20.0);
    EXPECT_EQ(o.mode, match::Mode::kTruth);
  }
  EXPECT_EQ(seen.size(), 16u);
  EXPECT_EQ(CellLabel(d, d.cells[5]),
            "motion=fuzzy arrival_cm=1.0 camera.noise_sigma=0 predictor=gh");
}

TEST_F(AblationIoTest, OverridesWinAndTheConfigIsTheBase) {
  Write("base.yaml", "latency_ms: 70\npredictor: gh\nseed: 9\n");
  const std::string path = Write("d.yaml", R"(
config: base.yaml
duration_s: 30
factors:
  fuzzy_backward: [true, false]
  fuzzy_near_band_cm: [0.05, 0]
)");
  AblationOverrides o;
  o.duration_s = 5;
  o.matches = 4;
  o.mode = match::Mode::kVision;
  const AblationDesign d = LoadAblationDesign(path, o);
  ASSERT_EQ(d.cells.size(), 4u);
  EXPECT_EQ(d.seed, 9u);
  EXPECT_EQ(d.matches, 4);
  for (const AblationCell& c : d.cells) {
    EXPECT_EQ(c.options.latency_ms, 70);
    EXPECT_EQ(c.options.predictor, predict::PredictorKind::kGh);
    EXPECT_EQ(c.options.duration_s, 5.0);
    EXPECT_EQ(c.options.mode, match::Mode::kVision);
    EXPECT_EQ(c.options.settings[0].rules.has_value(), c.levels[0] == 1);
    EXPECT_EQ(c.options.settings[0].gains.near_band_cm, c.levels[1] == 0 ? 0.05 : 0.0);
    EXPECT_FALSE(c.options.settings[1].rules.has_value());
  }
}

TEST_F(AblationIoTest, ListedCellsAreAFractionalDesign) {
  const AblationDesign d = LoadAblationDesign(Write("d.yaml", R"(
factors:
  motion: [fuzzy, proportional]
  latency_ms: [35, 70]
cells:
  - {motion: fuzzy, latency_ms: 35}
  - {motion: proportional, latency_ms: 70}
)"));
  EXPECT_FALSE(d.full_factorial);
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_EQ(d.cells[1].options.latency_ms, 70);
  EXPECT_EQ(d.cells[1].options.yellow_controller, ControllerKind::kProportional);
}

TEST_F(AblationIoTest, BadDesignsAreRefusedWithFileLineAndKey) {
  const auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string e = ErrorOf("factors:\n  camera.nois_sigma: [0, 4]\n");
  EXPECT_TRUE(has(e, "nois_sigma")) << e;
  EXPECT_TRUE(has(e, "d.yaml")) << e;
  e = ErrorOf("factors:\n  motion: [fuzzy]\n");
  EXPECT_TRUE(has(e, "d.yaml:2")) << e;
  EXPECT_TRUE(has(e, "2 to 4 levels")) << e;
  e = ErrorOf("factors:\n  latency_ms: [35, 35]\n");
  EXPECT_TRUE(has(e, "repeats")) << e;
  e = ErrorOf("factors:\n  motion: [fuzzy, pid]\n");
  EXPECT_TRUE(has(e, "d.yaml:2")) << e;
  EXPECT_TRUE(has(e, "'pid'")) << e;
  e = ErrorOf("factors:\n  motion: [fuzzy, proportional]\n  fuzzy_backward: [true, false]\n");
  EXPECT_TRUE(has(e, "d.yaml:3")) << e;
  EXPECT_TRUE(has(e, "fuzzy only")) << e;
  e = ErrorOf("factors:\n  arrival_rule: [task, controller]\n  arrival_cm: [1.7, 1]\n");
  EXPECT_TRUE(has(e, "arrival_cm")) << e;
  EXPECT_TRUE(has(e, "controller's own")) << e;
  e = ErrorOf(
      "factors:\n  latency_ms: [35, 70]\ncells:\n  - {latency_ms: 35}\n  - {latency_ms: 35}\n");
  EXPECT_TRUE(has(e, "duplicate cell")) << e;
  e = ErrorOf("factors:\n  latency_ms: [35, 7000]\n");
  EXPECT_TRUE(has(e, "latency_ms")) << e;
  AblationOverrides mode;
  mode.mode = match::Mode::kTruth;
  e = ErrorOf("factors:\n  mode: [truth, vision]\n", mode);
  EXPECT_TRUE(has(e, "--mode")) << e;
  e = ErrorOf("factors:\n  seed: [1, 2]\n");
  EXPECT_TRUE(has(e, "cannot be a factor")) << e;
  e = ErrorOf("factor:\n  seed: [1, 2]\n");
  EXPECT_FALSE(e.empty());
  EXPECT_EQ(ErrorOf("factors:\n  latency_ms: [35, 70]\n"), "");
}

}  // namespace
}  // namespace sb::io
