#pragma once
// The baseline ("the preceding one"): eq. (2) of section 1, forward only, then a separate
// turn to the desired heading once at the target position.

#include <string>

#include "controller/arrival.h"
#include "controller/motion.h"

namespace sb::controller {

/// Proportional controller: ProportionalControl until the arrival radius (the task's, or
/// under ArrivalRule::kController gains.arrive_radius_cm), TurnControl (eq. 16) inside it.
/// Stateless: the phase is decided from the inputs alone.
class ProportionalController : public MotionController {
 public:
  /// Validates limits, gains and arrival (std::invalid_argument).
  ProportionalController(const MotionLimits& limits, const MotionGains& gains,
                         const Arrival& arrival = Arrival{});
  /// See MotionController::Drive.
  WheelCommand Drive(const Pose2& robot, const Pose2& target) const override;
  /// ControllerKind::kProportional.
  ControllerKind kind() const override { return ControllerKind::kProportional; }

 private:
  MotionLimits limits_;
  MotionGains gains_;
  Arrival arrival_;
};

}  // namespace sb::controller
