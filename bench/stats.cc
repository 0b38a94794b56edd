#include "bench/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sb::bench {
namespace {

// Continued fraction for the incomplete beta (modified Lentz).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIter = 300;
  constexpr double kEps = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIter; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < kEps) break;
  }
  return h;
}

// P(a, x) by its series (x < a + 1) and Q(a, x) by Lentz's continued fraction (else).
double GammaSeries(double a, double x) {
  double sum = 1.0 / a, term = sum;
  for (int n = 1; n < 1000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

double GammaContinuedFraction(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

void CheckLevel(double level) {
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("confidence level must be in (0, 1)");
  }
}

}  // namespace

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("NormalQuantile: p must be in (0, 1)");
  // Acklam's coefficients.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x = 0.0;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - kLow) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley refinement against the exact CDF.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * 3.14159265358979323846) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double IncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0 && b > 0.0)) throw std::invalid_argument("IncompleteBeta: a, b must be > 0");
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double ln_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(ln_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

double IncompleteGammaP(double a, double x) {
  if (!(a > 0.0)) throw std::invalid_argument("IncompleteGammaP: a must be > 0");
  if (!(x > 0.0)) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? GammaSeries(a, x) : 1.0 - GammaContinuedFraction(a, x);
}

double GammaQuantile(double p, double a) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("GammaQuantile: p must be in (0, 1)");
  if (!(a > 0.0)) throw std::invalid_argument("GammaQuantile: a must be > 0");
  // Bracket, then bisect: P(a, .) is monotone; the bracket ends are exact multiples.
  double lo = 0.0, hi = std::max(1.0, a);
  while (IncompleteGammaP(a, hi) < p) lo = hi, hi *= 2.0;
  for (int i = 0; i < 300 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (IncompleteGammaP(a, mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Interval PoissonExact(double k, double level) {
  CheckLevel(level);
  if (!(k >= 0.0) || !std::isfinite(k)) throw std::invalid_argument("PoissonExact: k must be >= 0");
  const double alpha = 1.0 - level;
  const double lo = k > 0.0 ? GammaQuantile(0.5 * alpha, k) : 0.0;
  return {k, lo, GammaQuantile(1.0 - 0.5 * alpha, k + 1.0)};
}

double StudentTCdf(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("StudentTCdf: df must be > 0");
  const double x = df / (df + t * t);
  const double tail = 0.5 * IncompleteBeta(0.5 * df, 0.5, x);
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("StudentTQuantile: p must be in (0, 1)");
  if (!(df > 0.0)) throw std::invalid_argument("StudentTQuantile: df must be > 0");
  if (p == 0.5) return 0.0;
  // Bracket, then bisect: the CDF is monotone, and 200 halvings reach double precision.
  double lo = -1.0, hi = 1.0;
  while (StudentTCdf(lo, df) > p) lo *= 2.0;
  while (StudentTCdf(hi, df) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::fabs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentTCdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanCi MeanConfidence(const std::vector<double>& x, double level) {
  CheckLevel(level);
  if (x.empty()) throw std::invalid_argument("MeanConfidence: empty sample");
  MeanCi r;
  r.n = static_cast<int>(x.size());
  double sum = 0.0;
  for (double v : x) sum += v;
  r.mean = sum / r.n;
  r.lo = r.hi = r.mean;
  if (r.n < 2) return r;
  double ss = 0.0;
  for (double v : x) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / (r.n - 1));
  const double t = StudentTQuantile(0.5 + 0.5 * level, r.n - 1);
  const double half = t * r.sd / std::sqrt(static_cast<double>(r.n));
  r.lo = r.mean - half;
  r.hi = r.mean + half;
  return r;
}

MeanCi PairedDifference(const std::vector<double>& a, const std::vector<double>& b, double level) {
  if (a.size() != b.size()) throw std::invalid_argument("PairedDifference: sizes differ");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return MeanConfidence(d, level);
}

MeanCi CountRate(const std::vector<double>& counts, double level) {
  MeanCi r = MeanConfidence(counts, level);  // n, mean and sd of the sample
  double total = 0.0;
  for (double c : counts) {
    if (!(c >= 0.0)) throw std::invalid_argument("CountRate: counts must be >= 0");
    total += c;
  }
  // Goals are counts: the t-interval's mean - t s / sqrt(n) goes below 0 for rare
  // goals and few matches. The Garwood interval of the total is exact for Poisson
  // counts, and our goals are near Poisson (variance / mean 1.02 and 0.87 over 200
  // truth-mode matches, docs/notes/match.md). Where they are overdispersed the
  // Poisson interval is too narrow, so the total is scaled by the dispersion
  // phi = s^2 / mean when above 1 (quasi-Poisson): phi * Garwood(total / phi) / n.
  // Never narrower than Garwood's; analytic, no resampling, so summaries reproduce.
  const double phi = r.n >= 2 && r.mean > 0.0 ? std::max(1.0, r.sd * r.sd / r.mean) : 1.0;
  const Interval g = PoissonExact(total / phi, level);
  r.lo = phi * g.lo / r.n;
  r.hi = phi * g.hi / r.n;
  return r;
}

MeanCi ForReport(MeanCi m) {
  m.shown = m.n >= kMinIntervalN;
  return m;
}

Interval QuantileInterval(const std::vector<double>& x, double q, double level) {
  if (x.empty()) throw std::invalid_argument("QuantileInterval: empty sample");
  std::vector<double> s = x;
  std::sort(s.begin(), s.end());
  const double n = static_cast<double>(s.size());
  const double z = NormalQuantile(0.5 + 0.5 * level);
  const double half = z * std::sqrt(n * q * (1.0 - q));
  const auto rank = [&](double r) {
    return s[static_cast<std::size_t>(std::clamp(r, 0.0, n - 1.0))];
  };
  return {Quantile(s, q), rank(std::floor(n * q - half) - 1.0), rank(std::ceil(n * q + half))};
}

Interval Wilson(int successes, int n, double level) {
  CheckLevel(level);
  if (n <= 0 || successes < 0 || successes > n) {
    throw std::invalid_argument("Wilson: need 0 <= successes <= n and n > 0");
  }
  const double z = NormalQuantile(0.5 + 0.5 * level);
  const double p = static_cast<double>(successes) / n;
  const double z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / (1.0 + z2n);
  // At p = 0 or 1 the bound is exactly 0 or 1; rounding would leave ~1e-17.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == n ? 1.0 : std::min(1.0, centre + half);
  return {p, lo, hi};
}

WinDrawLoss CountWinDrawLoss(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("CountWinDrawLoss: sizes differ");
  WinDrawLoss w;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) {
      ++w.wins;
    } else if (a[i] < b[i]) {
      ++w.losses;
    } else {
      ++w.draws;
    }
  }
  return w;
}

}  // namespace sb::bench
