#include "common/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sb {
namespace {

TEST(Rng, DeriveGivesDistinctReproducibleStreams) {
  EXPECT_EQ(Derive(7, 1), Derive(7, 1));
  EXPECT_NE(Derive(7, 1), Derive(7, 2));
  EXPECT_NE(Derive(7, 1), Derive(8, 1));
}

TEST(Rng, GaussianHasUnitMomentsAndIsReproducible) {
  Rng a(123), b(123);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double g = Gaussian(a);
    ASSERT_EQ(g, Gaussian(b));
    ASSERT_TRUE(std::isfinite(g));
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);  // 4.5 sigma of the mean's spread
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0, 0.015);
}

TEST(Rng, UniformStaysInRange) {
  Rng r(5);
  for (int i = 0; i < 10000; ++i) {
    const double u = Uniform(r, -2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
  }
}

}  // namespace
}  // namespace sb
