#include "match/options.h"

#include <cmath>
#include <stdexcept>

namespace sb::match {
namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

void Validate(const MatchOptions& o) {
  if (!(o.duration_s > 0.0) || !std::isfinite(o.duration_s) || o.duration_s > 86400.0) {
    throw std::invalid_argument("duration_s must be in (0, 86400]");
  }
  if (o.period_ms < 1 || o.period_ms > 1000)
    throw std::invalid_argument("period_ms must be 1..1000");
  if (o.latency_ms < 0 || o.latency_ms > 2000)
    throw std::invalid_argument("latency_ms must be 0..2000");
  const auto& n = o.truth_noise;
  if (!(n.pos_sigma_m >= 0.0) || !(n.heading_sigma_rad >= 0.0) || !(n.drop_rate >= 0.0) ||
      !(n.drop_rate < 1.0)) {
    throw std::invalid_argument("truth_noise: sigmas must be >= 0 and drop_rate in [0, 1)");
  }
  if (o.stuck_s && !(*o.stuck_s > 0.0)) throw std::invalid_argument("referee.stuck_s must be > 0");
  if (o.forecast_steps < 0 || o.forecast_steps > 1000) {
    throw std::invalid_argument("forecast_steps must be 0..1000");
  }
  const Faults& f = o.faults;
  if (!(f.drop_burst_per_s >= 0.0) || !(f.drop_burst_per_s <= 100.0)) {
    throw std::invalid_argument("faults.drop_burst_per_s must be in [0, 100]");
  }
  if (f.drop_burst_frames < 0 || f.drop_burst_frames > 100000) {
    throw std::invalid_argument("faults.drop_burst_frames must be 0..100000");
  }
  if (f.drop_burst_per_s > 0.0 && f.drop_burst_frames < 1) {
    throw std::invalid_argument("faults.drop_burst_per_s needs drop_burst_frames >= 1");
  }
  for (const auto& b : f.battery_out_s) {
    if (b && !(*b >= 0.0 && *b <= 86400.0)) {
      throw std::invalid_argument("faults.battery_out_s must be in [0, 86400]");
    }
  }
  for (const auto& s : o.settings) s.gains.Validate();
  for (const auto& r : o.initial.robots) {
    if (r.id.id < 0 || r.id.id >= kRobotsPerTeam)
      throw std::invalid_argument("robot id out of range");
    if (!Finite(r.pose) || !std::isfinite(r.twist.vx) || !std::isfinite(r.twist.vy) ||
        !std::isfinite(r.twist.omega)) {
      throw std::invalid_argument("robot placement is not finite");
    }
    if (r.goto_target && !Finite(*r.goto_target)) throw std::invalid_argument("goto is not finite");
  }
}

}  // namespace sb::match
