// Each sub-controller against its equation on worked examples (paper units).
#include "controller/subcontrollers.h"

#include <gtest/gtest.h>

#include "controller/motion.h"
#include "controller/proportional.h"

#include <cmath>

#include "common/angle.h"

namespace sb::controller {
namespace {

constexpr double kMax = 120.0;  // cm/s
// Worked examples use d >= 10 cm, where k_d*d exceeds the creep floor, so the pure law holds.

TEST(ControllerEquations, ForwardMatchesEq10) {
  MotionGains g;
  // d = 50 cm, theta_t = 30, theta_r = 10: theta_e = 20.
  // V_L = 0.85*50 - 0.12*20 = 40.1, V_R = 42.5 + 2.4 = 44.9.
  const WheelSpeedsCmps w = ForwardControl(50.0, 30.0, 10.0, g, kMax);
  EXPECT_NEAR(w.left, 40.1, 1e-9);
  EXPECT_NEAR(w.right, 44.9, 1e-9);
}

TEST(ControllerEquations, ForwardWrapsAcross180) {
  MotionGains g;
  // theta_t = 170, theta_r = -170: raw 340 -> wrapped -20 (turn clockwise, the short way).
  const WheelSpeedsCmps w = ForwardControl(20.0, 170.0, -170.0, g, kMax);
  EXPECT_NEAR(w.left, 17.0 + 2.4, 1e-9);
  EXPECT_NEAR(w.right, 17.0 - 2.4, 1e-9);
  // theta_t = -175, theta_r = 175: raw -350 -> +10.
  const WheelSpeedsCmps w2 = ForwardControl(20.0, -175.0, 175.0, g, kMax);
  EXPECT_NEAR(w2.left, 17.0 - 1.2, 1e-9);
  EXPECT_NEAR(w2.right, 17.0 + 1.2, 1e-9);
}

TEST(ControllerEquations, BackwardMatchesEq14FromTheRear) {
  MotionGains g;
  // Target straight behind: theta_r = 0, theta_t = 180 -> rear error 0: straight back.
  WheelSpeedsCmps w = BackwardControl(40.0, 180.0, 0.0, g, kMax);
  EXPECT_NEAR(w.left, -34.0, 1e-9);
  EXPECT_NEAR(w.right, -34.0, 1e-9);
  // theta_r = 0, theta_t = 160: rear heading 180, error wrap(160-180) = -20.
  // V_L = -(34 + 0.12*(-20)) = -31.6, V_R = -(34 - 0.12*(-20)) = -36.4.
  w = BackwardControl(40.0, 160.0, 0.0, g, kMax);
  EXPECT_NEAR(w.left, -31.6, 1e-9);
  EXPECT_NEAR(w.right, -36.4, 1e-9);
  // V_R - V_L = -4.8 < 0: clockwise, which swings the rear (at 180) towards 160. Correct.
  EXPECT_LT(w.right - w.left, 0.0);
  // Wrapping: theta_r = 170, theta_t = -20: rear at -10, error -10.
  w = BackwardControl(40.0, -20.0, 170.0, g, kMax);
  EXPECT_NEAR(w.left, -(34.0 - 1.2), 1e-9);
  EXPECT_NEAR(w.right, -(34.0 + 1.2), 1e-9);
}

TEST(ControllerEquations, TurnMatchesEq16) {
  MotionGains g;
  WheelSpeedsCmps w = TurnControl(90.0, 30.0, g, kMax);  // e = 60
  EXPECT_NEAR(w.left, -12.0, 1e-9);
  EXPECT_NEAR(w.right, 12.0, 1e-9);
  w = TurnControl(-170.0, 170.0, g, kMax);  // raw -340 -> +20
  EXPECT_NEAR(w.left, -4.0, 1e-9);
  EXPECT_NEAR(w.right, 4.0, 1e-9);
  w = TurnControl(0.0, 180.0, g, kMax);  // e = -180 wraps to +180
  EXPECT_NEAR(w.left, -36.0, 1e-9);
  EXPECT_NEAR(w.right, 36.0, 1e-9);
}

TEST(ControllerEquations, SaturationKeepsTheRatio) {
  MotionGains g;
  // d = 200 cm, e = 50: raw (170 - 6, 170 + 6) = (164, 176) -> scaled by 120/176.
  const WheelSpeedsCmps w = ForwardControl(200.0, 50.0, 0.0, g, kMax);
  EXPECT_NEAR(w.right, 120.0, 1e-9);
  EXPECT_NEAR(w.left, 164.0 * 120.0 / 176.0, 1e-9);
  EXPECT_NEAR(w.left / w.right, 164.0 / 176.0, 1e-12);
}

TEST(ControllerEquations, CreepFloorNearTheTarget) {
  MotionGains g;                                      // creep 5 cm/s, slope 2/s
  EXPECT_NEAR(TranslationCmps(10.0, g), 8.5, 1e-12);  // paper law
  EXPECT_NEAR(TranslationCmps(4.0, g), 5.0, 1e-12);   // floor
  EXPECT_NEAR(TranslationCmps(1.0, g), 2.0, 1e-12);   // ramp to zero
  EXPECT_EQ(TranslationCmps(0.0, g), 0.0);
  g.creep_speed_cmps = 0.0;
  EXPECT_NEAR(TranslationCmps(4.0, g), 3.4, 1e-12);
}

TEST(ControllerProportional, Eq2ThenTurnAtTheTarget) {
  ProportionalController c(MotionLimits{}, MotionGains{});
  // Robot at origin facing +x, target 0.5 m ahead and 30 deg left: d = 50 cm.
  const double tx = 0.5 * std::cos(DegToRad(30.0));
  const double ty = 0.5 * std::sin(DegToRad(30.0));
  WheelCommand w = c.Drive({0, 0, 0}, {tx, ty, 0});
  EXPECT_NEAR(w.left_mps, 0.01 * (42.5 - 3.6), 1e-9);
  EXPECT_NEAR(w.right_mps, 0.01 * (42.5 + 3.6), 1e-9);
  // Within the arrive radius: turn only (eq. 16), desired 90 deg from 0 -> +-18 cm/s.
  w = c.Drive({0, 0, 0}, {0.002, 0.0, DegToRad(90.0)});
  EXPECT_NEAR(w.left_mps, -0.18, 1e-9);
  EXPECT_NEAR(w.right_mps, 0.18, 1e-9);
}

TEST(ControllerProportional, RejectsNanPose) {
  ProportionalController c(MotionLimits{}, MotionGains{});
  EXPECT_THROW(c.Drive({std::nan(""), 0, 0}, {0, 0, 0}), std::invalid_argument);
}

TEST(ControllerFactory, UnknownNameThrows) {
  EXPECT_THROW(ParseChoice<ControllerKind>("pid", "controller"), std::invalid_argument);
  EXPECT_EQ(MakeMotionController(ControllerKind::kProportional, MotionLimits{})->kind(),
            ControllerKind::kProportional);
  EXPECT_EQ(MakeMotionController(ControllerKind::kFuzzy, MotionLimits{})->kind(),
            ControllerKind::kFuzzy);
}

}  // namespace
}  // namespace sb::controller
