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
  if (!std::isfinite(wheel_track_m) || wheel_track_m <= 0.0) {
    throw std::invalid_argument("MotionLimits.wheel_track_m: must be finite and > 0");
  }
}

std::string DefaultFllPath() { return std::string(SB_CONTROLLER_DIR) + "/fuzzy_shoot.fll"; }

const std::string& EmbeddedFll() {
  static const std::string text(kEmbeddedFuzzyShootFll);
  return text;
}

std::unique_ptr<MotionController> MakeMotionController(const std::string& name,
                                                       const MotionLimits& limits,
                                                       const std::string& fll_path) {
  return MakeMotionController(name, limits, fll_path, MotionGains{});
}

std::unique_ptr<MotionController> MakeMotionController(const std::string& name,
                                                       const MotionLimits& limits,
                                                       const std::string& fll_path,
                                                       const MotionGains& gains) {
  if (name == "proportional") return std::make_unique<ProportionalController>(limits, gains);
  if (name == "fuzzy") {
    if (fll_path.empty()) {
      return std::make_unique<FuzzyController>(limits, gains, EmbeddedFll(),
                                               "embedded fuzzy_shoot.fll", false);
    }
    return FuzzyController::FromFile(limits, gains, fll_path);
  }
  throw std::invalid_argument("unknown motion controller '" + name +
                              "' (expected 'proportional' or 'fuzzy')");
}

}  // namespace sb::controller
