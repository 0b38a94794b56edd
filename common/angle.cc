#include "common/angle.h"

#include <cmath>

namespace sb {

double WrapAngle(double rad) {
  double a = std::remainder(rad, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

double WrapDegrees(double deg) {
  double a = std::remainder(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  return a;
}

}  // namespace sb
