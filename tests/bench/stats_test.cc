#include "bench/stats.h"

#include <gtest/gtest.h>

#include "common/rng.h"

#include <cmath>
#include <random>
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

TEST(StatsTest, IncompleteGammaMatchesClosedForms) {
  for (double x : {0.1, 0.7, 1.0, 2.5, 6.0, 15.0}) {
    EXPECT_NEAR(IncompleteGammaP(1.0, x), 1.0 - std::exp(-x), 1e-13) << x;
    EXPECT_NEAR(IncompleteGammaP(2.0, x), 1.0 - std::exp(-x) * (1.0 + x), 1e-13) << x;
    EXPECT_NEAR(IncompleteGammaP(0.5, x), std::erf(std::sqrt(x)), 1e-13) << x;
  }
  EXPECT_EQ(IncompleteGammaP(3.0, 0.0), 0.0);
  // The quantile inverts it: the exponential's median is ln 2.
  EXPECT_NEAR(GammaQuantile(0.5, 1.0), std::log(2.0), 1e-12);
  EXPECT_NEAR(IncompleteGammaP(7.5, GammaQuantile(0.9, 7.5)), 0.9, 1e-12);
  EXPECT_THROW(GammaQuantile(0.0, 1.0), std::invalid_argument);
}

TEST(StatsTest, PoissonExactMatchesGarwoodTables) {
  // Exact 95 % limits for a Poisson count k (chi-square tables, halved).
  const struct {
    int k;
    double lo, hi;
  } table[] = {{0, 0.0, 3.689},    {1, 0.0253, 5.572},  {2, 0.242, 7.225},   {5, 1.623, 11.668},
               {6, 2.202, 13.059}, {10, 4.795, 18.390}, {20, 12.217, 30.889}};
  for (const auto& t : table) {
    const Interval i = PoissonExact(t.k);
    EXPECT_DOUBLE_EQ(i.estimate, t.k);
    EXPECT_NEAR(i.lo, t.lo, 1e-3) << t.k;
    EXPECT_NEAR(i.hi, t.hi, 1e-3) << t.k;
  }
  EXPECT_EQ(PoissonExact(0).lo, 0.0);
  EXPECT_NEAR(PoissonExact(0).hi, -std::log(0.025), 1e-12);  // P(0 | mu) = e^-mu = 2.5 %
  EXPECT_THROW(PoissonExact(-1), std::invalid_argument);
}

TEST(StatsTest, CountRateNeverGoesBelowZero) {
  // 1 goal in each of 10 matches (no spread): Garwood(10) / 10.
  const MeanCi even = CountRate(std::vector<double>(10, 1.0));
  EXPECT_DOUBLE_EQ(even.mean, 1.0);
  EXPECT_NEAR(even.lo, 0.4795, 1e-4);
  EXPECT_NEAR(even.hi, 1.8390, 1e-4);
  // No goals in 20 matches: [0, 3.689 / 20], where the t-interval is [0, 0].
  const MeanCi none = CountRate(std::vector<double>(20, 0.0));
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 3.689 / 20, 1e-4);
  // One match with 3 goals in 10: the t-interval goes to -0.38; this one does not.
  // s^2 = 0.9, mean 0.3: dispersion 3, so Garwood(3 / 3 = 1) * 3 / 10.
  std::vector<double> rare(10, 0.0);
  rare[4] = 3;
  EXPECT_LT(MeanConfidence(rare).lo, -0.3);
  const MeanCi r = CountRate(rare);
  EXPECT_NEAR(r.lo, 0.0253 * 0.3, 1e-4);
  EXPECT_NEAR(r.hi, 5.572 * 0.3, 1e-3);
  EXPECT_NEAR(r.sd, std::sqrt(0.9), 1e-12);
  // Overdispersed: 0 x 6, 5 x 4: mean 2, s^2 = 60 / 9, phi = 10 / 3, Garwood(6) * phi / 10.
  const MeanCi od = CountRate({0, 0, 0, 5, 0, 5, 0, 5, 0, 5});
  EXPECT_NEAR(od.lo, 2.202 / 3, 1e-3);
  EXPECT_NEAR(od.hi, 13.059 / 3, 1e-3);
  EXPECT_THROW(CountRate({1, -1}), std::invalid_argument);
  EXPECT_THROW(CountRate({}), std::invalid_argument);
}

TEST(StatsTest, CountRateCoversPoissonAndOverdispersedGoals) {
  // Goals per match drawn Poisson (mean 3.8) and negative binomial (mean 3.8, variance
  // 2.5 x the mean, as gamma-mixed Poisson): 20 matches a bench, 2000 benches each. The
  // interval covers the true rate about 95 % of the time (at least: exact intervals are
  // conservative), where the unscaled Garwood interval falls short on the overdispersed.
  Rng rng(11);
  const double mu = 3.8, phi = 2.5;
  int poisson_in = 0, nb_in = 0, nb_plain_in = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    std::vector<double> p(20), nb(20);
    std::poisson_distribution<int> pois(mu);
    std::gamma_distribution<double> mix(mu / (phi - 1.0), phi - 1.0);
    double total = 0.0;
    for (int i = 0; i < 20; ++i) {
      p[i] = pois(rng);
      nb[i] = std::poisson_distribution<int>(mix(rng))(rng);
      total += nb[i];
    }
    const MeanCi a = CountRate(p), b = CountRate(nb);
    poisson_in += a.lo <= mu && mu <= a.hi ? 1 : 0;
    nb_in += b.lo <= mu && mu <= b.hi ? 1 : 0;
    const Interval g = PoissonExact(total);
    nb_plain_in += g.lo / 20 <= mu && mu <= g.hi / 20 ? 1 : 0;
  }
  EXPECT_GE(poisson_in / 2000.0, 0.94);
  EXPECT_LE(poisson_in / 2000.0, 0.99);
  EXPECT_GE(nb_in / 2000.0, 0.93);
  EXPECT_LT(nb_plain_in / 2000.0, 0.90);
}

TEST(StatsTest, ReportsShowNoIntervalBelowTenMatches) {
  EXPECT_EQ(kMinIntervalN, 10);
  std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_FALSE(ForReport(MeanConfidence(x)).shown);
  EXPECT_FALSE(ForReport(CountRate(x)).shown);
  x.push_back(10);
  EXPECT_TRUE(ForReport(MeanConfidence(x)).shown);
  EXPECT_TRUE(ForReport(CountRate(x)).shown);
  // The bare statistics still compute the interval: only reports leave it out.
  EXPECT_TRUE(MeanConfidence({1, 2}).shown);
}

}  // namespace
}  // namespace sb::bench
