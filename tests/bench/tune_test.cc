#include "bench/tune.h"

#include <gtest/gtest.h>

#include "controller/fuzzy.h"

namespace sb::bench {
namespace {

TEST(TuneTest, ParametersStartAtThePapersValuesInsideTheirBoxes) {
  for (auto kind : {match::ControllerKind::kFuzzy, match::ControllerKind::kProportional}) {
    const auto p = TuneParameters(kind);
    EXPECT_EQ(p.size(), kind == match::ControllerKind::kFuzzy ? 6u : 2u);
    std::vector<double> x;
    for (const auto& q : p) {
      EXPECT_LE(q.lo, q.start) << q.name;
      EXPECT_LE(q.start, q.hi) << q.name;
      x.push_back(q.start);
    }
    const match::ControllerSettings s = SettingsFromParameters(kind, x);
    EXPECT_EQ(s.gains.k_d, controller::MotionGains{}.k_d);
    EXPECT_EQ(s.gains.k_a, controller::MotionGains{}.k_a);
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

// Every tuned fuzzy parameter reaches the rule base: moving it changes the output.
TEST(TuneTest, EachFuzzyParameterChangesTheController) {
  const auto p = TuneParameters(match::ControllerKind::kFuzzy);
  std::vector<double> x0;
  for (const auto& q : p) x0.push_back(q.start);
  auto out = [](const match::ControllerSettings& s, double d, double r, double t) {
    const controller::FuzzyController c(controller::MotionLimits{}, s.gains, s.rules->text, "x",
                                        false);
    return c.EvaluateInputs({d, r, t}).blended.left;
  };
  const auto base = SettingsFromParameters(match::ControllerKind::kFuzzy, x0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<double> x = x0;
    x[i] = p[i].start + 0.3 * (p[i].hi - p[i].start);
    const auto s = SettingsFromParameters(match::ControllerKind::kFuzzy, x);
    bool changed = false;
    for (double d : {0.8, 1.02, 1.2, 2.0, 4.0, 30.0}) {
      for (double r = -150; r <= 150; r += 50) {
        for (double t = -160; t <= 160; t += 40) {
          changed = changed || std::abs(out(s, d, r, t) - out(base, d, r, t)) > 1e-6;
        }
      }
    }
    EXPECT_TRUE(changed) << p[i].name;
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
