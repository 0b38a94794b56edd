#include "controller/arrival.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb::controller {

void Arrival::Validate() const {
  if (!(std::isfinite(radius_cm) && radius_cm > 0.0 && radius_cm <= 50.0)) {
    throw std::invalid_argument("Arrival.radius_cm: must be in (0, 50], got " +
                                std::to_string(radius_cm));
  }
  if (!(std::isfinite(heading_tol_deg) && heading_tol_deg >= 0.0 && heading_tol_deg < 90.0)) {
    throw std::invalid_argument("Arrival.heading_tol_deg: must be in [0, 90), got " +
                                std::to_string(heading_tol_deg));
  }
}

std::optional<WheelSpeedsCmps> ArrivalTurn(const Arrival& a, double d_cm, double theta_d_deg,
                                           double theta_r_deg, const MotionGains& g,
                                           double max_cmps) {
  if (a.rule != ArrivalRule::kTask || !(d_cm < a.radius_cm)) return std::nullopt;
  // At the position: the control force is "recalculated for turning" (section 1).
  if (std::abs(WrapDegrees(theta_d_deg - theta_r_deg)) <= a.heading_tol_deg) {
    return WheelSpeedsCmps{};
  }
  return TurnControl(theta_d_deg, theta_r_deg, g, max_cmps);
}

}  // namespace sb::controller
