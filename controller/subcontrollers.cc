#include "controller/subcontrollers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb::controller {
namespace {

void RequireNonNegative(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument(std::string("MotionGains.") + name +
                                ": must be finite and >= 0, got " + std::to_string(v));
  }
}

}  // namespace

void MotionGains::Validate() const {
  RequireNonNegative(k_d, "k_d");
  RequireNonNegative(k_a, "k_a");
  RequireNonNegative(k_a_turn, "k_a_turn");
  RequireNonNegative(creep_speed_cmps, "creep_speed_cmps");
  RequireNonNegative(creep_gain_per_s, "creep_gain_per_s");
  RequireNonNegative(arrive_radius_cm, "arrive_radius_cm");
  RequireNonNegative(near_band_cm, "near_band_cm");
}

WheelSpeedsCmps SaturateKeepRatio(WheelSpeedsCmps w, double max_cmps) {
  const double m = std::max(std::abs(w.left), std::abs(w.right));
  if (m > max_cmps && m > 0.0) {
    const double s = max_cmps / m;
    w.left *= s;
    w.right *= s;
  }
  return w;
}

double TranslationCmps(double d_cm, const MotionGains& g) {
  const double creep = std::min(g.creep_speed_cmps, g.creep_gain_per_s * d_cm);
  return std::max(g.k_d * d_cm, creep);
}

WheelSpeedsCmps ForwardControl(double d_cm, double theta_t_deg, double theta_r_deg,
                               const MotionGains& g, double max_cmps) {
  const double e = WrapDegrees(theta_t_deg - theta_r_deg);  // eq. (9), wrapped
  const double v = TranslationCmps(d_cm, g);
  return SaturateKeepRatio({v - g.k_a * e, v + g.k_a * e}, max_cmps);  // eq. (10)
}

WheelSpeedsCmps BackwardControl(double d_cm, double theta_t_deg, double theta_r_deg,
                                const MotionGains& g, double max_cmps) {
  // eq. (13) measured from the rear (theta_r + 180), wrapped to (-180, 180].
  const double e = WrapDegrees(theta_t_deg - theta_r_deg - 180.0);
  const double v = TranslationCmps(d_cm, g);
  const double vl = v + g.k_a * e;  // eq. (14)
  const double vr = v - g.k_a * e;
  return SaturateKeepRatio({-vl, -vr}, max_cmps);
}

WheelSpeedsCmps TurnControl(double theta_d_deg, double theta_r_deg, const MotionGains& g,
                            double max_cmps) {
  const double e = WrapDegrees(theta_d_deg - theta_r_deg);                // eq. (15)
  return SaturateKeepRatio({-g.k_a_turn * e, g.k_a_turn * e}, max_cmps);  // eq. (16)
}

WheelSpeedsCmps ProportionalControl(double d_cm, double theta_t_deg, double theta_r_deg,
                                    const MotionGains& g, double max_cmps) {
  return ForwardControl(d_cm, theta_t_deg, theta_r_deg, g, max_cmps);  // eq. (2)
}

}  // namespace sb::controller
