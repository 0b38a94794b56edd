// The ball predictors say when they coast: a running filter that fused no
// measurement in its last update (missed frame, NaN, outlier) is coasting, and
// counts it; a fused measurement or a re-initialisation ends it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vision/predict/ball_filter.h"

namespace sb::predict {
namespace {

class CoastingTest : public ::testing::TestWithParam<PredictorKind> {};

TEST_P(CoastingTest, MissedFramesCoastAndAMeasurementEndsIt) {
  const auto p = MakeBallPredictor(GetParam(), PredictorConfig{});
  const double T = 0.035;
  EXPECT_FALSE(p->coasting());
  p->Update(std::nullopt, 0.0);  // nothing to coast on before the first measurement
  EXPECT_FALSE(p->coasting());
  EXPECT_EQ(p->stats().coasted, 0);
  for (int k = 0; k < 5; ++k) {
    p->Update(Vec2{0.01 * k, 0.0}, (k + 1) * T);
    EXPECT_FALSE(p->coasting());
  }
  for (int k = 0; k < 4; ++k) {
    p->Update(std::nullopt, (6 + k) * T);
    EXPECT_TRUE(p->coasting());
    EXPECT_EQ(p->coast_frames(), k + 1);
  }
  // A NaN measurement is no measurement.
  p->Update(Vec2{std::numeric_limits<double>::quiet_NaN(), 0.0}, 10 * T);
  EXPECT_EQ(p->coast_frames(), 5);
  EXPECT_EQ(p->stats().coasted, 5);
  // Roughly where the coasting filter expects it: fused, no longer coasting.
  p->Update(p->PredictAt(11 * T).pos, 11 * T);
  EXPECT_FALSE(p->coasting());
  EXPECT_EQ(p->coast_frames(), 0);
  EXPECT_EQ(p->stats().coasted, 5);
}

TEST_P(CoastingTest, AnOutlierCoastsAndTheReinitialisationEndsIt) {
  PredictorConfig c;
  c.reinit_after = 3;
  const auto p = MakeBallPredictor(GetParam(), c);
  const double T = 0.035;
  for (int k = 0; k < 5; ++k) p->Update(Vec2{0.0, 0.0}, k * T);
  p->Update(Vec2{0.5, 0.5}, 5 * T);  // 70 cm away: rejected
  EXPECT_EQ(p->stats().outliers, 1);
  EXPECT_TRUE(p->coasting());
  p->Update(Vec2{0.5, 0.5}, 6 * T);
  EXPECT_EQ(p->coast_frames(), 2);
  p->Update(Vec2{0.5, 0.5}, 7 * T);  // the third: a real jump, restart on it
  EXPECT_EQ(p->stats().reinits, 1);
  EXPECT_FALSE(p->coasting());
  EXPECT_EQ(p->stats().coasted, 2);
  p->Reset();
  EXPECT_FALSE(p->coasting());
  EXPECT_EQ(p->coast_frames(), 0);
}

INSTANTIATE_TEST_SUITE_P(BothFilters, CoastingTest,
                         ::testing::Values(PredictorKind::kKalman, PredictorKind::kGh));

}  // namespace
}  // namespace sb::predict
