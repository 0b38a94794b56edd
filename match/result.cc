#include "match/result.h"

#include <algorithm>
#include <cmath>

#include "common/stats.h"

namespace sb::match {

ErrorStats Summarize(const std::vector<double>& samples) {
  ErrorStats s;
  s.n = static_cast<int>(samples.size());
  if (samples.empty()) return s;
  double ss = 0.0;
  for (double v : samples) {
    ss += v * v;
    s.max = std::max(s.max, v);
  }
  s.rmse = std::sqrt(ss / s.n);
  s.p95 = Quantile(samples, 0.95);
  return s;
}

}  // namespace sb::match
