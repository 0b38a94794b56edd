#include "controller/proportional.h"

#include <cmath>
#include <stdexcept>

#include "common/angle.h"

namespace sb::controller {

ProportionalController::ProportionalController(const MotionLimits& limits, const MotionGains& gains,
                                               const Arrival& arrival)
    : limits_(limits), gains_(gains), arrival_(arrival) {
  limits_.Validate();
  gains_.Validate();
  arrival_.Validate();
}

WheelCommand ProportionalController::Drive(const Pose2& robot, const Pose2& target) const {
  RequireFinitePose(robot, "robot");
  RequireFinitePose(target, "target");
  // SI -> paper units (cm, degrees) at the boundary.
  const double dx_cm = 100.0 * (target.x - robot.x);
  const double dy_cm = 100.0 * (target.y - robot.y);
  const double d_cm = std::hypot(dx_cm, dy_cm);
  const double theta_r_deg = RadToDeg(robot.theta);
  const double max_cmps = 100.0 * limits_.max_wheel_speed_mps;
  WheelSpeedsCmps w;
  if (const auto turn =
          ArrivalTurn(arrival_, d_cm, RadToDeg(target.theta), theta_r_deg, gains_, max_cmps)) {
    w = *turn;  // the task's arrival, the same rule as every law's
  } else if (arrival_.rule == ArrivalRule::kController && d_cm < gains_.arrive_radius_cm) {
    // At the position: the control force is "recalculated for turning".
    w = TurnControl(RadToDeg(target.theta), theta_r_deg, gains_, max_cmps);
  } else {
    const double theta_t_deg = RadToDeg(std::atan2(dy_cm, dx_cm));
    w = ProportionalControl(d_cm, theta_t_deg, theta_r_deg, gains_, max_cmps);
  }
  return {0.01 * w.left, 0.01 * w.right};  // cm/s -> m/s
}

}  // namespace sb::controller
