#include "sim/demo.h"

#include <algorithm>
#include <cmath>

#include "common/angle.h"

namespace sb::sim {

DemoDriver::DemoDriver(const SimConfig& config, std::uint64_t seed, double wander,
                       std::int64_t period_ticks)
    : robot_(config.robot),
      wander_(std::clamp(wander, 0.0, 1.0)),
      period_ticks_(std::max<std::int64_t>(1, period_ticks)),
      rng_(Derive(seed, 0xd3)) {}

const std::array<WheelCommand, kNumRobots>& DemoDriver::Commands(const WorldState& s) {
  if (s.tick >= next_update_ || s.tick < last_tick_) {
    Update(s);
    next_update_ = s.tick + period_ticks_;
  }
  last_tick_ = s.tick;
  return out_;
}

void DemoDriver::Update(const WorldState& s) {
  const double vmax = robot_.max_wheel_speed_mps;
  if (updates_++ % 6 == 0) {
    for (WheelCommand& w : random_) {
      w = {Uniform(rng_, -vmax, vmax), Uniform(rng_, -vmax, vmax)};
    }
  }
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& r = s.robots[i];
    // Head for the ball, forwards or backwards, whichever needs less turning.
    const double dx = s.ball.pos.x - r.pose.x, dy = s.ball.pos.y - r.pose.y;
    // Both angles are in (-pi, pi], so one correction wraps the difference.
    double err = std::atan2(dy, dx) - r.pose.theta;
    if (err > kPi) err -= 2.0 * kPi;
    if (err <= -kPi) err += 2.0 * kPi;
    double dir = 1.0;
    if (std::abs(err) > 0.5 * kPi) {
      err += err > 0.0 ? -kPi : kPi;
      dir = -1.0;
    }
    const double v = dir * vmax * std::max(0.0, std::cos(err));
    const double turn = 0.6 * vmax * std::clamp(2.0 * err, -1.0, 1.0);
    const WheelCommand chase{std::clamp(v - turn, -vmax, vmax), std::clamp(v + turn, -vmax, vmax)};
    out_[i] = {(1.0 - wander_) * chase.left_mps + wander_ * random_[i].left_mps,
               (1.0 - wander_) * chase.right_mps + wander_ * random_[i].right_mps};
  }
}

}  // namespace sb::sim
