#include "controller/motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "controller/fuzzy.h"
#include "controller/fuzzy_shoot_fll.h"  // generated: kEmbeddedFuzzyShootFll
#include "controller/proportional.h"

namespace sb::controller {

void RequireFinitePose(const Pose2& p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    throw std::invalid_argument(std::string("MotionController::Drive: ") + what +
                                " pose is not finite");
  }
}

void MotionLimits::Validate() const {
  if (!std::isfinite(max_wheel_speed_mps) || max_wheel_speed_mps <= 0.0) {
    throw std::invalid_argument("MotionLimits.max_wheel_speed_mps: must be finite and > 0");
  }
}

std::string DefaultFllPath() { return std::string(SB_CONTROLLER_DIR) + "/fuzzy_shoot.fll"; }

const std::string& EmbeddedFll() {
  static const std::string text(kEmbeddedFuzzyShootFll);
  return text;
}

std::unique_ptr<MotionController> MakeMotionController(ControllerKind kind,
                                                       const MotionLimits& limits,
                                                       const RuleBase* rules) {
  return MakeMotionController(kind, limits, rules, MotionGains{});
}

std::unique_ptr<MotionController> MakeMotionController(ControllerKind kind,
                                                       const MotionLimits& limits,
                                                       const RuleBase* rules,
                                                       const MotionGains& gains,
                                                       const Arrival& arrival) {
  switch (kind) {
    case ControllerKind::kProportional:
      return std::make_unique<ProportionalController>(limits, gains, arrival);
    case ControllerKind::kFuzzy:
      if (!rules) {
        return std::make_unique<FuzzyController>(limits, gains, EmbeddedFll(),
                                                 "embedded fuzzy_shoot.fll", false, arrival);
      }
      return std::make_unique<FuzzyController>(limits, gains, rules->text, rules->source,
                                               rules->fis, arrival);
  }
  throw std::invalid_argument("MakeMotionController: unknown controller kind");
}

}  // namespace sb::controller
