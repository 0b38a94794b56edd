#include "vision/predict/robot_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/angle.h"
#include "common/rng.h"

namespace sb::predict {
namespace {

constexpr double kT = 0.035;

// A robot driving a circle at 0.4 m/s, turning at 2 rad/s: the heading crosses ±π
// every 3.14 s.
Pose2 CircleTruth(double t) {
  const double w = 2.0, r = 0.2;
  const double th = WrapAngle(0.5 * kPi + w * t);  // starts heading +y ... crosses π at 0.785 s
  return {r * std::cos(w * t), r * std::sin(w * t), th};
}

TEST(RobotFilter, HeadingAcrossPlusMinusPiDoesNotJump) {
  Rng rng(Derive(5, 5));
  RobotFilter f;
  double prev_theta = 0.0;
  int crossings = 0;
  for (int k = 0; k < 150; ++k) {  // 5.25 s: two crossings of ±π
    const double t = k * kT;
    Pose2 z = CircleTruth(t);
    z.x += 0.002 * Gaussian(rng);
    z.y += 0.002 * Gaussian(rng);
    z.theta = WrapAngle(z.theta + 0.02 * Gaussian(rng));
    f.Update(z, t);
    const Pose2 p = f.pose();
    ASSERT_GT(p.theta, -kPi);
    ASSERT_LE(p.theta, kPi);
    if (k >= 10) {
      EXPECT_LT(std::abs(WrapAngle(p.theta - CircleTruth(t).theta)), 0.05) << k;
      EXPECT_NEAR(f.twist().omega, 2.0, 0.5) << k;  // no 2π/T spike at the crossing
      EXPECT_LT(std::hypot(p.x - CircleTruth(t).x, p.y - CircleTruth(t).y), 0.01) << k;
      if (std::abs(p.theta - prev_theta) > kPi) ++crossings;
    }
    prev_theta = p.theta;
  }
  EXPECT_EQ(crossings, 2);
  // Velocity along the circle: 0.4 m/s.
  EXPECT_NEAR(std::hypot(f.twist().vx, f.twist().vy), 0.4, 0.05);
}

TEST(RobotFilter, PredictAtExtrapolatesAndWraps) {
  RobotFilter f;
  // Straight line at 0.5 m/s along +x, heading just below π, turning +1 rad/s.
  for (int k = 0; k < 20; ++k) {
    const double t = k * kT;
    f.Update(Pose2{0.5 * t, 0.0, WrapAngle(3.0 + 1.0 * t)}, t);
  }
  const double t_last = 19 * kT;
  const Pose2 p = f.PredictAt(t_last + 0.2);
  EXPECT_NEAR(p.x, 0.5 * (t_last + 0.2), 1e-6);
  EXPECT_NEAR(WrapAngle(p.theta - (3.0 + t_last + 0.2)), 0.0, 1e-6);
  EXPECT_GT(p.theta, -kPi);
  EXPECT_LE(p.theta, kPi);
  EXPECT_EQ(f.PredictAt(0.0), f.pose());
}

TEST(RobotFilter, NanSafeMissingFramesAndPlacement) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RobotFilter f;
  f.Update(Pose2{nan, 0.0, 0.0}, 0.0);
  EXPECT_FALSE(f.initialized());
  for (int k = 0; k < 10; ++k) f.Update(Pose2{0.1 * k * kT, 0.0, 0.0}, k * kT);
  f.Update(Pose2{0.0, nan, 0.0}, 10 * kT);
  f.Update(Pose2{0.0, 0.0, std::numeric_limits<double>::infinity()}, 11 * kT);
  f.Update(std::nullopt, 12 * kT);
  f.Update(Pose2{0.0, 0.0, 0.0}, nan);
  EXPECT_EQ(f.nan_rejected(), 4);
  const Pose2 p = f.pose();
  EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta));
  EXPECT_NEAR(p.x, 0.1 * 12 * kT, 1e-3);  // coasted at 0.1 m/s
  // Placed 0.5 m away (kickoff): starts again there.
  f.Update(Pose2{-0.5, 0.3, 1.0}, 13 * kT);
  EXPECT_EQ(f.pose().x, -0.5);
  EXPECT_EQ(f.twist(), Twist{});
  EXPECT_THROW(RobotFilter(RobotFilterConfig{.g_pos = -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sb::predict
