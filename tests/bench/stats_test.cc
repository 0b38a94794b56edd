#include "bench/stats.h"

#include <gtest/gtest.h>

#include "common/rng.h"

#include <cmath>
#include <stdexcept>

namespace sb::bench {
namespace {

TEST(StatsTest, NormalQuantileMatchesTables) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-9);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.01), -2.326347874040841, 1e-9);
  EXPECT_THROW(NormalQuantile(0.0), std::invalid_argument);
}

TEST(StatsTest, StudentTQuantileMatchesTables) {
  // Two-sided 95 % critical values from standard tables.
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706204736, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), 2.776445105, 1e-7);
  EXPECT_NEAR(StudentTQuantile(0.975, 9), 2.262157163, 1e-7);
  EXPECT_NEAR(StudentTQuantile(0.975, 99), 1.984216952, 1e-7);
  EXPECT_NEAR(StudentTQuantile(0.025, 9), -2.262157163, 1e-7);
  // Large df tends to the normal.
  EXPECT_NEAR(StudentTQuantile(0.975, 1e6), 1.96, 1e-3);
}

TEST(StatsTest, StudentTCdfIsSymmetricAndMonotone) {
  for (double df : {1.0, 3.0, 30.0}) {
    EXPECT_NEAR(StudentTCdf(0.0, df), 0.5, 1e-12);
    double prev = 0.0;
    for (double t = -5.0; t <= 5.0; t += 0.5) {
      const double c = StudentTCdf(t, df);
      EXPECT_NEAR(c + StudentTCdf(-t, df), 1.0, 1e-12);
      EXPECT_GE(c, prev);
      prev = c;
    }
  }
  // df = 1 is the Cauchy distribution: CDF = 1/2 + atan(t)/pi.
  EXPECT_NEAR(StudentTCdf(2.0, 1.0), 0.5 + std::atan(2.0) / 3.14159265358979323846, 1e-12);
}

TEST(StatsTest, MeanConfidenceByHand) {
  // x = 1..5: mean 3, sd sqrt(2.5), t(0.975, 4) = 2.776445105.
  const MeanCi m = MeanConfidence({1, 2, 3, 4, 5});
  EXPECT_EQ(m.n, 5);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.sd, std::sqrt(2.5), 1e-12);
  const double half = 2.776445105 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(m.lo, 3.0 - half, 1e-7);
  EXPECT_NEAR(m.hi, 3.0 + half, 1e-7);
  const MeanCi one = MeanConfidence({4.0});
  EXPECT_EQ(one.lo, 4.0);
  EXPECT_EQ(one.hi, 4.0);
  EXPECT_THROW(MeanConfidence({}), std::invalid_argument);
}

TEST(StatsTest, PairedDifferenceIsTheMeanOfDifferences) {
  const std::vector<double> a = {5, 6, 3, 7}, b = {4, 5, 2, 4};  // the paper's table
  const MeanCi d = PairedDifference(a, b);
  EXPECT_DOUBLE_EQ(d.mean, 1.5);
  const MeanCi direct = MeanConfidence({1, 1, 1, 3});
  EXPECT_DOUBLE_EQ(d.lo, direct.lo);
  EXPECT_DOUBLE_EQ(d.hi, direct.hi);
  EXPECT_THROW(PairedDifference({1}, {1, 2}), std::invalid_argument);
}

TEST(StatsTest, WilsonIntervalByHand) {
  // 8 of 10 at 95 %: the textbook Wilson interval is [0.4902, 0.9433].
  const Interval w = Wilson(8, 10);
  EXPECT_DOUBLE_EQ(w.estimate, 0.8);
  EXPECT_NEAR(w.lo, 0.4902, 1e-4);
  EXPECT_NEAR(w.hi, 0.9433, 1e-4);
  const Interval zero = Wilson(0, 20);
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_GT(zero.hi, 0.0);
  const Interval all = Wilson(20, 20);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_LT(all.lo, 1.0);
  EXPECT_THROW(Wilson(3, 2), std::invalid_argument);
}

TEST(StatsTest, WinDrawLossAndQuantile) {
  const WinDrawLoss w = CountWinDrawLoss({3, 1, 2, 0}, {1, 1, 4, 0});
  EXPECT_EQ(w.wins, 1);
  EXPECT_EQ(w.draws, 2);
  EXPECT_EQ(w.losses, 1);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4, 5}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4, 5}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(Quantile({}, 0.5), 0.0);
}

TEST(StatsTest, QuantileIntervalUsesTheBinomialOrderStatistics) {
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  const Interval m = QuantileInterval(x, 0.5);
  EXPECT_DOUBLE_EQ(m.estimate, 50.5);
  EXPECT_DOUBLE_EQ(m.lo, 40.0);  // the classic ranks 40 and 61 for n = 100
  EXPECT_DOUBLE_EQ(m.hi, 61.0);
  // Coverage: the true median of U(0, 1) falls inside about 95 % of the time.
  Rng rng(7);
  int in = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    std::vector<double> u(200);
    for (double& v : u) v = Uniform(rng, 0.0, 1.0);
    const Interval c = QuantileInterval(u, 0.5);
    in += c.lo <= 0.5 && 0.5 <= c.hi ? 1 : 0;
  }
  EXPECT_NEAR(in / 2000.0, 0.95, 0.02);
  EXPECT_THROW(QuantileInterval({}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace sb::bench
