#pragma once
// Small statistics for the goal-rate experiments: means with Student-t
// confidence intervals, paired differences, Wilson intervals for rates.

#include <vector>

#include "common/stats.h"

namespace sb::bench {

/// A point estimate with a two-sided confidence interval.
struct Interval {
  double estimate = 0.0;  ///< mean or proportion
  double lo = 0.0;        ///< lower bound
  double hi = 0.0;        ///< upper bound
};

/// Mean, standard deviation and t-interval of a sample.
struct MeanCi {
  int n = 0;          ///< sample size
  double mean = 0.0;  ///< sample mean
  double sd = 0.0;    ///< sample standard deviation (n - 1 in the denominator)
  double lo = 0.0;    ///< lower confidence bound (= mean when n < 2)
  double hi = 0.0;    ///< upper confidence bound (= mean when n < 2)
};

/// Standard normal quantile Phi^-1(p), p in (0, 1) (Acklam's rational
/// approximation refined by one Halley step: |error| < 1e-12).
double NormalQuantile(double p);

/// Regularised incomplete beta function I_x(a, b) (continued fraction).
double IncompleteBeta(double a, double b, double x);

/// Student-t cumulative distribution with `df` degrees of freedom.
double StudentTCdf(double t, double df);

/// Student-t quantile (inverse CDF), p in (0, 1), df > 0.
double StudentTQuantile(double p, double df);

/// Mean with a two-sided `level` t-interval; throws std::invalid_argument when empty.
MeanCi MeanConfidence(const std::vector<double>& x, double level = 0.95);

/// Paired difference a[i] - b[i]: mean and t-interval; sizes must match.
MeanCi PairedDifference(const std::vector<double>& a, const std::vector<double>& b,
                        double level = 0.95);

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
