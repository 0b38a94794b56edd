#pragma once
// The task's arrival rule: where a robot stops translating and turns to its posture. It
// belongs to the skill layer, not to a motion law, so every law applies the same rule
// (ArrivalTurn at the top of each Drive) and a goal-rate comparison of two laws is not a
// comparison of two stopping radii.

#include <optional>

#include "common/choice.h"
#include "controller/subcontrollers.h"

namespace sb::controller {

/// Who decides where the robot stops translating.
enum class ArrivalRule {
  kTask,        ///< the task's radius, the same for every law (the default)
  kController,  ///< ablation only: each law's own stop (fuzzy: its rule base's Near term;
                ///< proportional: MotionGains::arrive_radius_cm)
};

/// The arrival setting of one team (paper units: cm, degrees).
struct Arrival {
  ArrivalRule rule = ArrivalRule::kTask;  ///< task (equal for every law) or the law's own
  /// Inside this distance to the target the robot stops translating and turns to the
  /// desired heading (eq. 16). 1.70 cm: the shipped fuzzy rule base's Near step, inside
  /// the 2 cm position tolerance of a posture.
  double radius_cm = 1.70;
  /// Inside the radius and within this heading error the robot stands still (0: the turn
  /// law runs until the heading error is 0).
  double heading_tol_deg = 0.0;
  /// Throws std::invalid_argument naming the field unless 0 < radius_cm <= 50 and
  /// 0 <= heading_tol_deg < 90 (both finite).
  void Validate() const;
};

/// The task's arrival: when `a` is the task's rule and d_cm < radius_cm, the turning
/// sub-controller's command towards theta_d (zero within heading_tol_deg), saturated;
/// nullopt when the motion law drives (farther out, or the law's own rule).
std::optional<WheelSpeedsCmps> ArrivalTurn(const Arrival& a, double d_cm, double theta_d_deg,
                                           double theta_r_deg, const MotionGains& g,
                                           double max_cmps);

}  // namespace sb::controller

/// Names of the arrival rules ("task", "controller").
template <>
struct sb::ChoiceTable<sb::controller::ArrivalRule> {
  static constexpr std::array<std::pair<controller::ArrivalRule, const char*>, 2> kNames{
      {{controller::ArrivalRule::kTask, "task"},
       {controller::ArrivalRule::kController, "controller"}}};
};
