#include "common/angle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sb {
namespace {

TEST(WrapAngle, StaysInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);  // -pi is excluded
  EXPECT_NEAR(WrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(WrapAngle(-7.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
  for (double a = -20.0; a < 20.0; a += 0.173) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-9);
  }
}

TEST(WrapDegrees, MatchesPaperConvention) {
  EXPECT_DOUBLE_EQ(WrapDegrees(180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapDegrees(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapDegrees(190.0), -170.0);
  EXPECT_DOUBLE_EQ(WrapDegrees(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(WrapDegrees(720.0 + 45.0), 45.0);
  EXPECT_NEAR(RadToDeg(DegToRad(33.0)), 33.0, 1e-12);
}

}  // namespace
}  // namespace sb
