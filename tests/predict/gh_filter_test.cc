#include "vision/predict/gh_filter.h"

#include <gtest/gtest.h>

namespace sb::predict {
namespace {

TEST(GhGains, NamedRelations) {
  EXPECT_DOUBLE_EQ(BenedictBordnerH(0.5), 1.0 / 6.0);
  const PredictorConfig c;
  EXPECT_DOUBLE_EQ(c.g, 0.5);
  EXPECT_DOUBLE_EQ(c.h, 1.0 / 6.0);
  const GhGains cd = CriticallyDampedGains(0.75);  // θ = 0.5
  EXPECT_DOUBLE_EQ(cd.h, 0.25);
  // Expanding memory: n = 0 takes the measurement, n = 1 the two-point slope.
  EXPECT_DOUBLE_EQ(ExpandingMemoryGains(0).g, 1.0);
  EXPECT_DOUBLE_EQ(ExpandingMemoryGains(1).g, 1.0);
  EXPECT_DOUBLE_EQ(ExpandingMemoryGains(1).h, 1.0);
  EXPECT_DOUBLE_EQ(ExpandingMemoryGains(2).g, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(ExpandingMemoryGains(2).h, 0.5);
}

TEST(GhStep, OneStepByHand) {
  // x̄ = 1 + 0.5·2 = 2, r = 2.5 - 2 = 0.5, x̂ = 2 + 0.4·0.5 = 2.2, v̂ = 2 + 0.1·0.5/0.5 = 2.1.
  const GhAxis out = GhStep({1.0, 2.0}, 2.5, 0.5, {0.4, 0.1});
  EXPECT_DOUBLE_EQ(out.x, 2.2);
  EXPECT_DOUBLE_EQ(out.v, 2.1);
}

// The filter against the textbook recursion worked by hand (g = 0.5, h = 0.25, steady
// gains from the start), including a variable time step and a missed frame.
TEST(GhBallFilter, MatchesTextbookRecursionByHand) {
  PredictorConfig c;
  c.g = 0.5;
  c.h = 0.25;
  c.startup_gains = false;
  c.gate_m = 10.0;  // metre-sized steps in this sequence
  GhBallFilter f(c);
  f.Update(Vec2{0.0, 0.0}, 0.0);  // x̂ = 0, v̂ = 0
  f.Update(Vec2{1.0, 0.0}, 1.0);
  // x: x̄ = 0, r = 1 -> x̂ = 0.5, v̂ = 0.25.   y: r = 0 -> 0, 0.
  EXPECT_DOUBLE_EQ(f.Estimate().pos.x, 0.5);
  EXPECT_DOUBLE_EQ(f.Estimate().vel.x, 0.25);
  EXPECT_DOUBLE_EQ(f.Estimate().pos.y, 0.0);
  f.Update(Vec2{3.0, 0.5}, 2.0);
  // x: x̄ = 0.75, r = 2.25 -> x̂ = 1.875, v̂ = 0.8125.   y: r = 0.5 -> 0.25, 0.125.
  EXPECT_DOUBLE_EQ(f.Estimate().pos.x, 1.875);
  EXPECT_DOUBLE_EQ(f.Estimate().vel.x, 0.8125);
  EXPECT_DOUBLE_EQ(f.Estimate().pos.y, 0.25);
  EXPECT_DOUBLE_EQ(f.Estimate().vel.y, 0.125);
  f.Update(Vec2{4.0, 0.5}, 3.0);
  // x: x̄ = 2.6875, r = 1.3125 -> 3.34375, 1.140625.   y: ȳ = 0.375, r = 0.125 -> 0.4375,
  // 0.15625.
  EXPECT_DOUBLE_EQ(f.Estimate().pos.x, 3.34375);
  EXPECT_DOUBLE_EQ(f.Estimate().vel.x, 1.140625);
  EXPECT_DOUBLE_EQ(f.Estimate().pos.y, 0.4375);
  EXPECT_DOUBLE_EQ(f.Estimate().vel.y, 0.15625);
  f.Update(Vec2{4.6, 0.5}, 3.5);  // half a step: T = 0.5 in both the predict and h·r/T
  // x̄ = 3.34375 + 0.5·1.140625 = 3.9140625, r = 0.6859375 -> x̂ = 4.25703125,
  // v̂ = 1.140625 + 0.25·0.6859375/0.5 = 1.48359375.
  EXPECT_NEAR(f.Estimate().pos.x, 4.25703125, 1e-12);
  EXPECT_NEAR(f.Estimate().vel.x, 1.48359375, 1e-12);
  f.Update(std::nullopt, 4.0);  // missed: predict only
  EXPECT_NEAR(f.Estimate().pos.x, 4.998828125, 1e-12);
  EXPECT_NEAR(f.Estimate().vel.x, 1.48359375, 1e-12);
  EXPECT_EQ(f.stats().missed, 1);
  EXPECT_EQ(f.stats().accepted, 5);
}

// Start-up gains: the first estimates equal the least-squares line through all the
// measurements so far (worked by hand), then the gains settle at (0.5, 1/6).
TEST(GhBallFilter, StartupGainsAreTheLeastSquaresLineFit) {
  PredictorConfig c;  // default g = 0.5, h = 1/6, startup gains on
  c.gate_m = 10.0;
  GhBallFilter f(c);
  const double z[] = {0, 2, 3, 7, 8, 10, 12};
  // Hand values: t=1 two-point (2, 2); t=2 LS of (0,0),(1,2),(2,3): slope 1.5, at t=2 19/6;
  // t=3 LS slope 11/5, 6.3; t=4 LS slope 2.1, 8.2; t=5 gains (11/21, 1/6): 71/7, 2.05;
  // t=6 steady (1/2, 1/6): 3387/280, 113/56.
  const double want_x[] = {0, 2.0, 19.0 / 6.0, 6.3, 8.2, 71.0 / 7.0, 3387.0 / 280.0};
  const double want_v[] = {0, 2.0, 1.5, 2.2, 2.1, 2.05, 113.0 / 56.0};
  for (int k = 0; k < 7; ++k) {
    f.Update(Vec2{z[k], -z[k]}, k);
    EXPECT_NEAR(f.Estimate().pos.x, want_x[k], 1e-12) << k;
    EXPECT_NEAR(f.Estimate().vel.x, want_v[k], 1e-12) << k;
    EXPECT_NEAR(f.Estimate().pos.y, -want_x[k], 1e-12) << k;
  }
  EXPECT_DOUBLE_EQ(f.NextGains().g, 0.5);
  EXPECT_DOUBLE_EQ(f.NextGains().h, 1.0 / 6.0);
}

TEST(GhBallFilter, PredictAtRollsWithDeceleration) {
  PredictorConfig c;
  GhBallFilter f(c);
  f.Update(Vec2{-0.5, 0.0}, 0.0);
  f.Update(Vec2{-0.5 + 0.035 * 0.6, 0.0}, 0.035);  // two-point velocity 0.6 m/s
  ASSERT_NEAR(f.Estimate().vel.x, 0.6, 1e-12);
  const BallState stop = f.PredictAt(100.0);
  EXPECT_NEAR(stop.pos.x, f.Estimate().pos.x + 0.36 / 0.6, 1e-9);  // v²/(2a)
  EXPECT_EQ(stop.vel, (Vec2{0.0, 0.0}));
  EXPECT_EQ(f.PredictAt(0.0), f.Estimate());  // the past: the estimate
}

}  // namespace
}  // namespace sb::predict
