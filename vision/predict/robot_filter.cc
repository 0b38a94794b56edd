#include "vision/predict/robot_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb::predict {
namespace {

void Require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("RobotFilterConfig.") + field + ": " + what);
}

bool GainsOk(double g, double h) {
  return std::isfinite(g) && std::isfinite(h) && g > 0.0 && g <= 1.0 && h > 0.0 &&
         2.0 * g + h < 4.0;
}

}  // namespace

void RobotFilterConfig::Validate() const {
  Require(GainsOk(g_pos, h_pos), "g_pos/h_pos", "need 0 < g <= 1, h > 0, 2g + h < 4");
  Require(GainsOk(g_theta, h_theta), "g_theta/h_theta", "need 0 < g <= 1, h > 0, 2g + h < 4");
  Require(std::isfinite(jump_reset_m) && jump_reset_m > 0.0, "jump_reset_m",
          "must be finite and > 0");
}

RobotFilter::RobotFilter(const RobotFilterConfig& config) : config_(config) { config_.Validate(); }

void RobotFilter::Reset() {
  const RobotFilterConfig c = config_;
  *this = RobotFilter(c);
}

void RobotFilter::Initialize(const Pose2& z, double time_s) {
  initialized_ = true;
  ax_ = {z.x, 0.0};
  ay_ = {z.y, 0.0};
  c_ = std::cos(z.theta);
  s_ = std::sin(z.theta);
  omega_ = 0.0;
  n_ = 1;
  t_last_ = time_s;
}

void RobotFilter::Update(std::optional<Pose2> measurement, double time_s) {
  if (!std::isfinite(time_s) || (initialized_ && time_s < t_last_)) {
    ++nan_rejected_;
    return;
  }
  const bool have = measurement && std::isfinite(measurement->x) && std::isfinite(measurement->y) &&
                    std::isfinite(measurement->theta);
  if (measurement && !have) ++nan_rejected_;
  if (!initialized_) {
    if (have) Initialize(*measurement, time_s);
    return;
  }
  const double dt = time_s - t_last_;
  // Predict: constant velocity, heading vector rotated by ω·dt.
  const double px = ax_.x + dt * ax_.v, py = ay_.x + dt * ay_.v;
  const double dth = omega_ * dt;
  const double pc = c_ * std::cos(dth) - s_ * std::sin(dth);
  const double ps = s_ * std::cos(dth) + c_ * std::sin(dth);
  if (!have) {
    ax_.x = px;
    ay_.x = py;
    c_ = pc;
    s_ = ps;
    t_last_ = time_s;
    return;
  }
  const Pose2 z = *measurement;
  if (std::hypot(z.x - px, z.y - py) > config_.jump_reset_m) {
    Initialize(z, time_s);  // placed somewhere else (or an id swap): start again
    return;
  }
  double gp = config_.g_pos, hp = config_.h_pos, gt = config_.g_theta, ht = config_.h_theta;
  if (config_.startup_gains) {
    const GhGains em = ExpandingMemoryGains(n_);
    gp = std::max(gp, em.g);
    hp = std::max(hp, em.h);
    gt = std::max(gt, em.g);
    ht = std::max(ht, em.h);
  }
  // Position: eqs. (5)-(6) per axis.
  const double rx = z.x - px, ry = z.y - py;
  ax_.x = px + gp * rx;
  ay_.x = py + gp * ry;
  // Heading: innovation = signed angle from the predicted to the measured unit vector.
  const double zc = std::cos(z.theta), zs = std::sin(z.theta);
  const double rt = std::atan2(pc * zs - ps * zc, pc * zc + ps * zs);
  const double upd = gt * rt;
  c_ = pc * std::cos(upd) - ps * std::sin(upd);
  s_ = ps * std::cos(upd) + pc * std::sin(upd);
  const double norm = std::hypot(c_, s_);  // renormalise against round-off drift
  c_ /= norm;
  s_ /= norm;
  if (dt > 0.0) {
    ax_.v += hp * rx / dt;
    ay_.v += hp * ry / dt;
    omega_ += ht * rt / dt;
  }
  ++n_;
  t_last_ = time_s;
}

Pose2 RobotFilter::pose() const { return {ax_.x, ay_.x, WrapAngle(std::atan2(s_, c_))}; }

Twist RobotFilter::twist() const { return {ax_.v, ay_.v, omega_}; }

Pose2 RobotFilter::PredictAt(double time_s) const {
  if (!std::isfinite(time_s) || time_s <= t_last_) return pose();
  const double dt = time_s - t_last_;
  return {ax_.x + dt * ax_.v, ay_.x + dt * ay_.v, WrapAngle(std::atan2(s_, c_) + omega_ * dt)};
}

}  // namespace sb::predict
