#pragma once
// Motion controllers: robot pose + target pose (target.theta = desired heading) -> wheel
// speeds. SI at this boundary (m, rad, m/s); the control laws inside work in the paper's
// cm, degrees and cm/s (see subcontrollers.h).

#include <memory>
#include <string>

#include "common/choice.h"
#include "common/types.h"
#include "controller/arrival.h"
#include "controller/subcontrollers.h"

namespace sb::controller {

/// Physical limits the controllers respect.
struct MotionLimits {
  double max_wheel_speed_mps = 1.2;  ///< top ground speed of a wheel; outputs saturate here
  /// Throws std::invalid_argument naming the field if a value is not finite and > 0.
  void Validate() const;
};

/// The motion controllers of the paper.
enum class ControllerKind {
  kFuzzy,         ///< forward / backward / turn blended by the rule base (eqs. 7-16)
  kProportional,  ///< the "preceding" proportional controller (eq. 2 of section 1)
};

/// A controller that drives a robot to a posture. Implementations are safe to call from
/// several threads (the fuzzy one serialises its engine with a mutex).
class MotionController {
 public:
  virtual ~MotionController() = default;
  /// Wheel speeds that move `robot` towards `target` (position and heading). Throws
  /// std::invalid_argument on a non-finite pose.
  virtual WheelCommand Drive(const Pose2& robot, const Pose2& target) const = 0;
  /// Which controller this is.
  virtual ControllerKind kind() const = 0;
};

/// A fuzzy rule base as text, read by io::LoadRuleBase (the controller reads no files).
struct RuleBase {
  std::string text;    ///< FuzzyLite Language, or MATLAB .fis when `fis`
  std::string source;  ///< where it came from, for messages ("'rules.fll'")
  bool fis = false;    ///< text is a MATLAB .fis file
};

/// Throws std::invalid_argument "MotionController::Drive: <what> pose is not finite".
void RequireFinitePose(const Pose2& p, const char* what);

/// The controller of `kind`: proportional (eq. 2 + final turn) or fuzzy (eqs. 7-16 blended by
/// the rule base). rules: nullptr = the shipped rule base embedded at build time. A
/// malformed rule base -> std::invalid_argument naming its source.
std::unique_ptr<MotionController> MakeMotionController(ControllerKind kind,
                                                       const MotionLimits& limits,
                                                       const RuleBase* rules = nullptr);

/// As above with explicit gains (default-constructed MotionGains are the paper's) and
/// arrival (default: the task's 1.70 cm for every law).
std::unique_ptr<MotionController> MakeMotionController(ControllerKind kind,
                                                       const MotionLimits& limits,
                                                       const RuleBase* rules,
                                                       const MotionGains& gains,
                                                       const Arrival& arrival = Arrival{});

/// Path of the shipped rule base in the source tree (compile definition SB_CONTROLLER_DIR).
std::string DefaultFllPath();

/// The shipped rule base's text, embedded at build time (works for installed binaries).
const std::string& EmbeddedFll();

}  // namespace sb::controller

/// Names of the controllers ("fuzzy", "proportional").
template <>
struct sb::ChoiceTable<sb::controller::ControllerKind> {
  static constexpr std::array<std::pair<controller::ControllerKind, const char*>, 2> kNames{
      {{controller::ControllerKind::kFuzzy, "fuzzy"},
       {controller::ControllerKind::kProportional, "proportional"}}};
};
