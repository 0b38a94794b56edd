// The task's arrival rule: one rule for every motion law (controller/arrival.h).
#include "controller/arrival.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/angle.h"
#include "controller/fuzzy.h"
#include "controller/fuzzy_shape.h"
#include "controller/motion.h"
#include "controller/proportional.h"

namespace sb::controller {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// A robot d_cm from the target (at the origin, desired heading 30 deg), seen at bearing b.
Pose2 RobotAt(double d_cm, double bearing_deg, double heading_deg) {
  const double b = bearing_deg * kPiD / 180.0;
  return {0.01 * d_cm * std::cos(b), 0.01 * d_cm * std::sin(b), heading_deg * kPiD / 180.0};
}
const Pose2 kTarget{0.0, 0.0, 30.0 * kPiD / 180.0};

std::unique_ptr<MotionController> Law(ControllerKind k, const Arrival& a,
                                      const MotionGains& g = MotionGains{}) {
  return MakeMotionController(k, MotionLimits{}, nullptr, g, a);
}

TEST(ArrivalTest, InsideTheRadiusEveryLawRunsTheSameTurn) {
  Arrival a;
  a.radius_cm = 3.0;
  const auto fuzzy = Law(ControllerKind::kFuzzy, a);
  const auto prop = Law(ControllerKind::kProportional, a);
  const MotionGains g;
  int checked = 0;
  for (double d : {0.0, 0.5, 1.5, 2.99}) {
    for (double b = -180; b < 180; b += 45) {
      for (double h = -170; h < 180; h += 35) {
        const Pose2 r = RobotAt(d, b, h);
        const WheelCommand u = fuzzy->Drive(r, kTarget), v = prop->Drive(r, kTarget);
        EXPECT_EQ(u, v) << d << " " << b << " " << h;
        // ... and it is eq. (16) towards the desired heading: a pure turn.
        const WheelSpeedsCmps t = TurnControl(30.0, RadToDeg(r.theta), g, 120.0);
        EXPECT_NEAR(u.left_mps, 0.01 * t.left, 1e-12);
        EXPECT_NEAR(u.right_mps, 0.01 * t.right, 1e-12);
        EXPECT_NEAR(u.left_mps, -u.right_mps, 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(ArrivalTest, TheRadiusMovesBothLaws) {
  // At 2.5 cm: outside the default 1.7 cm radius both laws translate; inside a 3 cm radius
  // both only turn. The fuzzy rule base's Near follows the radius, so it moves as well.
  for (ControllerKind k : {ControllerKind::kFuzzy, ControllerKind::kProportional}) {
    Arrival wide;
    wide.radius_cm = 3.0;
    const Pose2 r = RobotAt(2.5, 180.0, 10.0);  // target ahead, heading off by 20 deg
    const WheelCommand near = Law(k, Arrival{})->Drive(r, kTarget);
    const WheelCommand turn = Law(k, wide)->Drive(r, kTarget);
    EXPECT_GT(near.left_mps + near.right_mps, 0.01) << ChoiceName(k) << ": translates";
    EXPECT_NEAR(turn.left_mps + turn.right_mps, 0.0, 1e-12) << ChoiceName(k) << ": turns only";
  }
}

TEST(ArrivalTest, HeadingToleranceStandsStillOnlyInsideIt) {
  Arrival a;
  a.heading_tol_deg = 4.0;
  for (ControllerKind k : {ControllerKind::kFuzzy, ControllerKind::kProportional}) {
    const auto c = Law(k, a);
    EXPECT_EQ(c->Drive(RobotAt(1.0, 0.0, 33.0), kTarget), (WheelCommand{0.0, 0.0}));
    const WheelCommand out = c->Drive(RobotAt(1.0, 0.0, 36.0), kTarget);
    EXPECT_GT(out.left_mps, 1e-3) << ChoiceName(k)
                                  << ": turns clockwise (left wheel forward) to 30 deg";
    // Without a tolerance the same 3 deg error still turns.
    const WheelCommand no_tol = Law(k, Arrival{})->Drive(RobotAt(1.0, 0.0, 33.0), kTarget);
    EXPECT_GT(no_tol.left_mps, 1e-4) << ChoiceName(k);
  }
}

TEST(ArrivalTest, TheControllersOwnRuleIsTheOldConfound) {
  // Ablation level "controller": proportional stops at arrive_radius_cm (1.0), fuzzy at its
  // rule base's Near (1.70 cm): at 1.3 cm the fuzzy side turns, the proportional drives.
  Arrival own;
  own.rule = ArrivalRule::kController;
  const Pose2 r = RobotAt(1.3, 180.0, 10.0);
  const WheelCommand f = Law(ControllerKind::kFuzzy, own)->Drive(r, kTarget);
  const WheelCommand p = Law(ControllerKind::kProportional, own)->Drive(r, kTarget);
  EXPECT_NEAR(f.left_mps + f.right_mps, 0.0, 1e-9);
  EXPECT_GT(p.left_mps + p.right_mps, 0.005);
  EXPECT_EQ(ArrivalTurn(own, 0.1, 0.0, 50.0, MotionGains{}, 120.0), std::nullopt);
}

TEST(ArrivalTest, FuzzyWithoutBackwardRulesAndBandIsTheProportionalLaw) {
  // The ablation's corner cell: forward rules only, no Near band above the radius. Then
  // every rule outside the radius selects the forward sub-controller, eq. (10), which is
  // eq. (2): the fuzzy controller plays the proportional law.
  MotionGains g;
  g.near_band_cm = 0.0;
  const RuleBase fwd{WithoutBackwardRules(EmbeddedFll()), "forward only", false};
  const auto fuzzy = MakeMotionController(ControllerKind::kFuzzy, MotionLimits{}, &fwd, g);
  const auto prop = MakeMotionController(ControllerKind::kProportional, MotionLimits{}, nullptr, g);
  const auto shipped = MakeMotionController(ControllerKind::kFuzzy, MotionLimits{});
  int behind_differs = 0;
  for (double d : {0.5, 1.71, 1.76, 3.0, 12.0, 80.0}) {
    for (double b = -180; b < 180; b += 30) {
      for (double h = -175; h < 180; h += 25) {
        const Pose2 r = RobotAt(d, b, h);
        const WheelCommand u = fuzzy->Drive(r, kTarget), v = prop->Drive(r, kTarget);
        EXPECT_NEAR(u.left_mps, v.left_mps, 1e-9) << d << " " << b << " " << h;
        EXPECT_NEAR(u.right_mps, v.right_mps, 1e-9) << d << " " << b << " " << h;
        const WheelCommand s = shipped->Drive(r, kTarget);
        behind_differs += std::abs(s.left_mps - v.left_mps) > 1e-6 ? 1 : 0;
      }
    }
  }
  // The shipped rule base is not that law (its backward rules act with the target behind).
  EXPECT_GT(behind_differs, 50);
  EXPECT_THROW(WithoutBackwardRules(WithoutBackwardRules(EmbeddedFll())), std::invalid_argument);
}

TEST(ArrivalTest, ValidateNamesTheField) {
  Arrival a;
  a.radius_cm = 0.0;
  try {
    a.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius_cm"), std::string::npos);
  }
  a = Arrival{};
  a.heading_tol_deg = std::nan("");
  EXPECT_THROW(a.Validate(), std::invalid_argument);
  EXPECT_THROW(Law(ControllerKind::kProportional, a), std::invalid_argument);
}

}  // namespace
}  // namespace sb::controller
