// Bad input leaves both predictors sane: missed frames, a 30 cm outlier, NaN
// measurements and times, time going backwards, a real jump (kickoff placement).
// Each case runs two filters side by side on the same noisy data, one of them
// fed the disturbance, and compares.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/rng.h"
#include "tests/predict/truth.h"
#include "vision/predict/ball_filter.h"
#include "vision/predict/kalman_filter.h"

namespace sb::predict {
namespace {

using testing::Measure;
using testing::StraightRoll;

constexpr double kT = 0.035;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool Finite(const BallState& b) {
  return std::isfinite(b.pos.x) && std::isfinite(b.pos.y) && std::isfinite(b.vel.x) &&
         std::isfinite(b.vel.y);
}

class Robustness : public ::testing::TestWithParam<std::string> {
 protected:
  static BallState Truth(double t) {
    return StraightRoll({-0.5, 0.0}, {0.8, 0.3}, BallParams{}.rolling_decel_mps2, t);
  }
  std::vector<Vec2> Data(int frames) {
    Rng rng(Derive(77, 1));
    return Measure(Truth, frames, kT, 0.002, rng);
  }
  std::unique_ptr<BallPredictor> Make() {
    return MakeBallPredictor(ParseChoice<PredictorKind>(GetParam(), "predictor"),
                             PredictorConfig{});
  }
};

TEST_P(Robustness, MissingFramesPredictOnly) {
  const std::vector<Vec2> z = Data(40);
  auto p = Make();
  for (int k = 0; k < 40; ++k) {
    const bool missing = k >= 15 && k < 22;  // 7 frames (245 ms) unseen
    p->Update(missing ? std::nullopt : std::optional<Vec2>(z[k]), k * kT);
    ASSERT_TRUE(Finite(p->Estimate()));
    EXPECT_DOUBLE_EQ(p->last_time(), k * kT);
    if (k == 21) {  // end of the gap: coasted with the rolling model
      EXPECT_LT(Norm(p->Estimate().pos - Truth(k * kT).pos), 0.02) << GetParam();
    }
  }
  EXPECT_EQ(p->stats().missed, 7);
  EXPECT_LT(Norm(p->Estimate().pos - Truth(39 * kT).pos), 0.006);
}

TEST_P(Robustness, ThirtyCentimetreOutlierBarelyMovesTheEstimate) {
  const std::vector<Vec2> z = Data(40);
  auto clean = Make(), hit = Make();
  for (int k = 0; k < 40; ++k) {
    clean->Update(z[k], k * kT);
    Vec2 zk = z[k];
    if (k == 20) zk.x += 0.30;
    hit->Update(zk, k * kT);
    EXPECT_LT(Norm(hit->Estimate().pos - clean->Estimate().pos), 0.005) << k;
    EXPECT_LT(Norm(hit->Estimate().vel - clean->Estimate().vel), 0.05) << k;
  }
  EXPECT_EQ(hit->stats().outliers, 1);
  EXPECT_EQ(hit->stats().reinits, 0);
}

TEST_P(Robustness, NanMeasurementsAreIgnoredAndCounted) {
  const std::vector<Vec2> z = Data(40);
  auto with_nan = Make(), with_gap = Make();
  for (int k = 0; k < 40; ++k) {
    const bool bad = k % 7 == 3;
    with_nan->Update(bad ? Vec2{kNan, z[k].y} : z[k], k * kT);
    with_gap->Update(bad ? std::nullopt : std::optional<Vec2>(z[k]), k * kT);
    ASSERT_TRUE(Finite(with_nan->Estimate()));
    ASSERT_TRUE(Finite(with_nan->PredictAt(k * kT + 0.5)));
    // A NaN measurement is a missed frame, nothing more.
    EXPECT_EQ(with_nan->Estimate(), with_gap->Estimate()) << k;
  }
  EXPECT_EQ(with_nan->stats().nan_rejected, 6);
  // NaN and infinite times, and time going backwards, are ignored.
  const BallState before = with_nan->Estimate();
  with_nan->Update(Vec2{0.0, 0.0}, kNan);
  with_nan->Update(Vec2{0.0, 0.0}, std::numeric_limits<double>::infinity());
  with_nan->Update(Vec2{0.0, 0.0}, 0.5);
  EXPECT_EQ(with_nan->Estimate(), before);
  EXPECT_EQ(with_nan->stats().bad_time, 3);
  EXPECT_TRUE(Finite(with_nan->PredictAt(kNan)));
  EXPECT_TRUE(std::isinf(with_nan->TimeToReach({kNan, 0.0}, 0.05)));
  // A NaN first measurement does not initialise.
  auto fresh = Make();
  fresh->Update(Vec2{kNan, kNan}, 0.0);
  EXPECT_FALSE(fresh->initialized());
  EXPECT_TRUE(Finite(fresh->Estimate()));
}

TEST_P(Robustness, RealJumpIsFollowedAfterConsecutiveRejections) {
  // Ball at rest at (0.3, 0.2), then placed on the centre spot (kickoff).
  Rng rng(Derive(77, 2));
  auto p = Make();
  const PredictorConfig c;
  int k = 0;
  for (; k < 30; ++k) {
    p->Update(Vec2{0.3 + 0.002 * Gaussian(rng), 0.2 + 0.002 * Gaussian(rng)}, k * kT);
  }
  for (int j = 0; j < 10; ++j, ++k) {
    p->Update(Vec2{0.002 * Gaussian(rng), 0.002 * Gaussian(rng)}, k * kT);
    if (j < c.reinit_after - 1) {
      EXPECT_LT(Norm(p->Estimate().pos - Vec2{0.3, 0.2}), 0.01) << j;  // still rejected
    } else {
      EXPECT_LT(Norm(p->Estimate().pos), 0.01) << j;  // re-initialised at the new place
      EXPECT_LT(Norm(p->Estimate().vel), 0.3) << j;
    }
  }
  EXPECT_EQ(p->stats().reinits, 1);
}

TEST_P(Robustness, ResetAndUninitialisedState) {
  auto p = Make();
  EXPECT_FALSE(p->initialized());
  EXPECT_EQ(p->Estimate(), BallState{});
  EXPECT_TRUE(std::isinf(p->TimeToReach({0.0, 0.0}, 0.1)));
  p->Update(std::nullopt, 0.0);
  EXPECT_FALSE(p->initialized());
  p->Update(Vec2{0.1, 0.2}, 1.0);
  EXPECT_TRUE(p->initialized());
  EXPECT_EQ(p->Estimate().pos, (Vec2{0.1, 0.2}));
  EXPECT_EQ(p->TimeToReach({0.1, 0.25}, 0.1), 0.0);
  p->Reset();
  EXPECT_FALSE(p->initialized());
  EXPECT_EQ(p->stats(), PredictorStats{});
  EXPECT_STREQ(ChoiceName(p->kind()), GetParam().c_str());
}

TEST_P(Robustness, LatencyCompensationRollsForward) {
  const std::vector<Vec2> z = Data(20);
  auto p = Make();
  for (int k = 0; k < 20; ++k) p->Update(z[k], k * kT);
  // The controller asks for "capture time + latency" and a forecast from there.
  const double t = 19 * kT + 0.07;
  EXPECT_LT(Norm(p->PredictAt(t).pos - Truth(t).pos), 0.006);
  const std::vector<Vec2> fc = Forecast(*p, t, kT, 10);
  ASSERT_EQ(fc.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_LT(Norm(fc[i] - Truth(t + (i + 1) * kT).pos), 0.015) << i;
  }
  // Interception: when does the ball reach a point on its path?
  const Vec2 target = Truth(t + 0.5).pos;
  // From the last update: 70 ms latency + 0.5 s, less the last centimetre.
  const double want = 0.07 + 0.5 - 0.01 / Norm(Truth(t + 0.5).vel);
  EXPECT_NEAR(p->TimeToReach(target, 0.01), want, 0.04);  // 2 cm at 0.5 m/s
}

INSTANTIATE_TEST_SUITE_P(BothFilters, Robustness, ::testing::Values("gh", "kalman"),
                         [](const auto& info) { return info.param; });

TEST(MakeBallPredictor, UnknownNameAndBadConfigThrow) {
  EXPECT_THROW(ParseChoice<PredictorKind>("particle", "predictor"), std::invalid_argument);
  PredictorConfig c;
  c.g = 1.5;
  EXPECT_THROW(MakeBallPredictor(PredictorKind::kGh, c), std::invalid_argument);
  c = PredictorConfig{};
  c.meas_sigma_m = kNan;
  try {
    MakeBallPredictor(PredictorKind::kKalman, c);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("meas_sigma_m"), std::string::npos);
  }
}

TEST(KalmanBallFilter, CovarianceStaysSymmetricPositive) {
  const std::vector<Vec2> z = [] {
    Rng rng(Derive(77, 3));
    return Measure(
        [](double t) {
          return StraightRoll({0, 0}, {0.5, -0.5}, 0.3, t);
        },
        60, kT, 0.002, rng);
  }();
  KalmanBallFilter f{PredictorConfig{}};
  for (int k = 0; k < 60; ++k) {
    f.Update(k % 5 == 4 ? std::nullopt : std::optional<Vec2>(z[k]), k * kT);
    const auto& p = f.covariance();
    EXPECT_LT((p - p.transpose()).norm(), 1e-15);
    EXPECT_GT(p.diagonal().minCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace sb::predict
