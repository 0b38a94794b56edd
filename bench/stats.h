#pragma once
// Small statistics for the goal-rate experiments: exact Poisson intervals for goals per
// match, Student-t intervals for paired differences, Wilson intervals for rates.

#include <vector>

#include "common/stats.h"

namespace sb::bench {

/// A point estimate with a two-sided confidence interval.
struct Interval {
  double estimate = 0.0;  ///< mean or proportion
  double lo = 0.0;        ///< lower bound
  double hi = 0.0;        ///< upper bound
};

/// Below this many matches (or units) a report gives no interval: "n too small".
/// With so few the t quantile is wild (12.7 at n = 2) and an interval misleads.
constexpr int kMinIntervalN = 10;

/// The note a report gives instead of an interval when n < kMinIntervalN.
constexpr const char* kSmallNNote = "n too small";

/// Mean, standard deviation and confidence interval of a sample.
struct MeanCi {
  int n = 0;          ///< sample size
  double mean = 0.0;  ///< sample mean
  double sd = 0.0;    ///< sample standard deviation (n - 1 in the denominator)
  double lo = 0.0;    ///< lower confidence bound (= mean when n < 2)
  double hi = 0.0;    ///< upper confidence bound (= mean when n < 2)
  bool shown = true;  ///< false: n < kMinIntervalN, reports print kSmallNNote, no [lo, hi]
};

/// Standard normal quantile Phi^-1(p), p in (0, 1) (Acklam's rational
/// approximation refined by one Halley step: |error| < 1e-12).
double NormalQuantile(double p);

/// Regularised incomplete beta function I_x(a, b) (continued fraction).
double IncompleteBeta(double a, double b, double x);

/// Regularised lower incomplete gamma function P(a, x), a > 0 (series / continued fraction).
double IncompleteGammaP(double a, double x);

/// Quantile of the Gamma(a, 1) distribution (inverse of P(a, .)), p in (0, 1), a > 0.
double GammaQuantile(double p, double a);

/// Exact (Garwood) two-sided interval for the mean of a Poisson count observed as k:
/// [GammaQuantile(alpha/2, k), GammaQuantile(1 - alpha/2, k + 1)], the lower bound 0 at
/// k = 0 (the chi-square form divided by 2). k >= 0 need not be an integer (scaled counts).
Interval PoissonExact(double k, double level = 0.95);

/// Student-t cumulative distribution with `df` degrees of freedom.
double StudentTCdf(double t, double df);

/// Student-t quantile (inverse CDF), p in (0, 1), df > 0.
double StudentTQuantile(double p, double df);

/// Mean with a two-sided `level` t-interval; throws std::invalid_argument when empty.
MeanCi MeanConfidence(const std::vector<double>& x, double level = 0.95);

/// Paired difference a[i] - b[i]: mean and t-interval; sizes must match.
MeanCi PairedDifference(const std::vector<double>& a, const std::vector<double>& b,
                        double level = 0.95);

/// Mean count per match (goals) with an interval that cannot go below 0: the Garwood
/// interval of the total divided by n, widened for overdispersion (see stats.cc). The
/// sd is the sample's. Throws when empty or a count is negative.
MeanCi CountRate(const std::vector<double>& counts, double level = 0.95);

/// `m` marked for reports: `shown` is false when m.n < kMinIntervalN.
MeanCi ForReport(MeanCi m);

/// Wilson score interval of a proportion successes / n (n > 0).
Interval Wilson(int successes, int n, double level = 0.95);

/// The q-quantile of a sample with a distribution-free interval from order statistics:
/// the ranks n·q ∓ z·sqrt(n·q·(1−q)) (normal approximation to the binomial count of
/// samples below the true quantile), clamped to the sample. Throws when empty.
Interval QuantileInterval(const std::vector<double>& x, double q, double level = 0.95);

/// Wins, draws and losses of one side over a series.
struct WinDrawLoss {
  int wins = 0;    ///< matches the side won
  int draws = 0;   ///< level matches
  int losses = 0;  ///< matches the side lost
};

/// W/D/L of side a against side b, match by match (sizes must match).
WinDrawLoss CountWinDrawLoss(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sb::bench
