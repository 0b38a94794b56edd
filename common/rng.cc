#include "common/rng.h"

#include <cmath>

#include "common/angle.h"

namespace sb {

double Gaussian(Rng& rng) {
  // Box-Muller; u1 in (0, 1] so the log is finite.
  const double u1 = 1.0 - Uniform(rng, 0.0, 1.0);
  const double u2 = Uniform(rng, 0.0, 1.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace sb
