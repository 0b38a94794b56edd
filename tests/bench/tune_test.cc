#include "bench/tune.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/fuzzy.h"
#include "controller/motion.h"

namespace sb::bench {
namespace {

TEST(TuneTest, ParametersStartAtThePapersValuesInsideTheirBoxes) {
  for (auto kind : {match::ControllerKind::kFuzzy, match::ControllerKind::kProportional}) {
    const auto p = TuneParameters(kind);
    // Equal freedom: the same count for both laws, the arrival radius first.
    EXPECT_EQ(p.size(), 6u);
    EXPECT_EQ(p.at(0).name, "arrival_radius_cm");
    std::vector<double> x;
    for (const auto& q : p) {
      EXPECT_LE(q.lo, q.start) << q.name;
      EXPECT_LE(q.start, q.hi) << q.name;
      x.push_back(q.start);
    }
    const match::ControllerSettings s = SettingsFromParameters(kind, x);
    EXPECT_EQ(s.gains.k_d, controller::MotionGains{}.k_d);
    EXPECT_EQ(s.gains.k_a, controller::MotionGains{}.k_a);
    EXPECT_EQ(s.arrival.radius_cm, controller::Arrival{}.radius_cm);
    if (kind == match::ControllerKind::kFuzzy) {
      // The start is the shipped rule base, reshaped to its own breakpoints: same outputs.
      ASSERT_TRUE(s.rules.has_value());
      const controller::FuzzyController shipped(controller::MotionLimits{},
                                                controller::MotionGains{},
                                                controller::EmbeddedFll(), "shipped", false);
      const controller::FuzzyController start(controller::MotionLimits{}, controller::MotionGains{},
                                              s.rules->text, "start", false);
      for (double d : {0.5, 1.02, 3.0, 40.0}) {
        for (double r = -170; r < 180; r += 40) {
          for (double t = -175; t < 180; t += 35) {
            const auto a = shipped.EvaluateInputs({d, r, t}).blended;
            const auto b = start.EvaluateInputs({d, r, t}).blended;
            EXPECT_NEAR(a.left, b.left, 1e-9);
            EXPECT_NEAR(a.right, b.right, 1e-9);
          }
        }
      }
    }
  }
}

// Every tuned parameter of either law reaches its controller: moving it changes a wheel
// command somewhere on a grid of robot poses round a target.
TEST(TuneTest, EachParameterChangesTheController) {
  for (auto kind : {match::ControllerKind::kFuzzy, match::ControllerKind::kProportional}) {
    const auto p = TuneParameters(kind);
    std::vector<double> x0;
    for (const auto& q : p) x0.push_back(q.start);
    auto drive = [kind](const match::ControllerSettings& s, const Pose2& robot) {
      const auto c = controller::MakeMotionController(
          kind, controller::MotionLimits{}, s.rules ? &*s.rules : nullptr, s.gains, s.arrival);
      return c->Drive(robot, Pose2{0.0, 0.0, 0.5});
    };
    const auto base = SettingsFromParameters(kind, x0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::vector<double> x = x0;
      x[i] = p[i].start + 0.3 * (p[i].hi - p[i].start);
      const auto s = SettingsFromParameters(kind, x);
      bool changed = false;
      for (double d_cm : {0.8, 1.2, 2.0, 2.6, 4.0, 30.0}) {
        for (double b = -150; b <= 150; b += 50) {
          for (double h = -160; h <= 160; h += 40) {
            const double br = b * 3.14159265358979 / 180.0;
            const Pose2 robot{-0.01 * d_cm * std::cos(br), -0.01 * d_cm * std::sin(br),
                              h * 3.14159265358979 / 180.0};
            const WheelCommand u = drive(s, robot), v = drive(base, robot);
            changed =
                changed ||
                std::abs(u.left_mps - v.left_mps) + std::abs(u.right_mps - v.right_mps) > 1e-9;
          }
        }
      }
      EXPECT_TRUE(changed) << ChoiceName(kind) << " " << p[i].name;
    }
  }
}

// A short run on the kinematic plant: never worse than the start on the training seeds,
// within its budget, and scored on held-out seeds.
TEST(TuneTest, ShortRunImprovesOnTrainingSeedsWithinTheBudget) {
  TuneOptions t;
  t.kind = match::ControllerKind::kProportional;
  t.plant = Plant::kKinematic;
  t.budget = 12;
  t.train_trials = 10;
  t.test_trials = 20;
  int calls = 0;
  const TuneResult r = RunTune(t, [&](int k, double, double) { calls = k; });
  EXPECT_LE(r.evaluations, 12);
  EXPECT_EQ(calls, r.evaluations);
  EXPECT_LE(r.train_best, r.train_start);
  EXPECT_GT(r.test_start, 0.0);
  EXPECT_GT(r.test_best, 0.0);
  const auto again = RunTune(t);  // deterministic
  EXPECT_EQ(again.best, r.best);
}

}  // namespace
}  // namespace sb::bench
