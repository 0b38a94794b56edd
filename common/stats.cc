#include "common/stats.h"

#include <algorithm>
#include <cmath>

namespace sb {

double Quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(x.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(i);
  if (i + 1 >= x.size()) return x.back();
  return x[i] + frac * (x[i + 1] - x[i]);
}

}  // namespace sb
