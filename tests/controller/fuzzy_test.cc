// The fuzzy controller: rule file loading, rule coverage, blending, continuity.
#include "controller/fuzzy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <fl/Headers.h>

#include "common/angle.h"

namespace sb::controller {
namespace {

std::unique_ptr<FuzzyController> Shipped() {
  return std::make_unique<FuzzyController>(MotionLimits{}, MotionGains{}, EmbeddedFll(), "embedded",
                                           false);
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// What io::LoadRuleBase does, here so the controller tests need no io library.
std::unique_ptr<FuzzyController> FromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const bool fis = path.size() > 4 && path.substr(path.size() - 4) == ".fis";
  return std::make_unique<FuzzyController>(MotionLimits{}, MotionGains{}, ss.str(),
                                           "'" + path + "'", fis);
}

std::string ExpectInvalid(const std::string& path) {
  try {
    FromFile(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception for " << path;
  return "";
}

TEST(ControllerFuzzyRuleBase, ShippedFileLoadsAndMatchesTheEmbeddedCopy) {
  auto c = FromFile(DefaultFllPath());
  EXPECT_EQ(c->num_rules(), 26u);
  std::ifstream in(DefaultFllPath());
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), EmbeddedFll());
  // Rule 1 is the turn; of the 25 grid rules 19 choose Forward and 6 Backward.
  EXPECT_EQ(c->rule_kind(0), SubController::kTurn);
  int fwd = 0, back = 0;
  for (std::size_t i = 1; i < c->num_rules(); ++i) {
    fwd += c->rule_kind(i) == SubController::kForward;
    back += c->rule_kind(i) == SubController::kBackward;
  }
  EXPECT_EQ(fwd, 19);  // ahead and abeam, and behind with the desired heading opposite
  EXPECT_EQ(back, 6);  // behind with the desired heading within 90 degrees
}

TEST(ControllerFuzzyRuleBase, AllRulesFireOnAGrid) {
  auto c = Shipped();
  std::vector<double> best(c->num_rules(), 0.0);
  for (double d : {0.5, 1.02, 30.0}) {
    for (double tr = -179.0; tr <= 180.0; tr += 15.0) {
      for (double tt = -179.0; tt <= 180.0; tt += 15.0) {
        const FuzzyDetail r = c->EvaluateInputs({d, tr, tt});
        for (std::size_t i = 0; i < best.size(); ++i) {
          best[i] = std::max(best[i], r.rule_activation[i]);
        }
      }
    }
  }
  for (std::size_t i = 0; i < best.size(); ++i) {
    EXPECT_GT(best[i], 0.5) << "rule " << i + 1 << " never fires strongly";
  }
}

TEST(ControllerFuzzyRuleBase, MalformedOrMissingFilesAreRefusedWithTheFileName) {
  // (A missing file is io::LoadRuleBase's to refuse: tests/io.)
  // Not an FLL file at all: fuzzylite's parse error, with the file name.
  std::string path = WriteTemp("garbage.fll", "hello world\n");
  std::string msg = ExpectInvalid(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("import error"), std::string::npos) << msg;
  // Valid FLL that lacks an input the controller needs.
  std::string text = EmbeddedFll();
  text.replace(text.find("InputVariable: theta_t"), 22, "InputVariable: bearing");
  path = WriteTemp("no_theta_t.fll", text);
  msg = ExpectInvalid(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("theta_t"), std::string::npos) << msg;
  // fuzzylite's own error (unknown term class) is passed through with the file name.
  text = EmbeddedFll();
  const std::string from = "Triangle -90.000 0.000 90.000";
  text.replace(text.find(from), from.size(), "Wobbly 1 2 3");
  path = WriteTemp("bad_term.fll", text);
  msg = ExpectInvalid(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("Wobbly"), std::string::npos) << msg;
  // Right structure but an output term that is not a Constant.
  text = EmbeddedFll();
  const std::string from2 = "term: turn Constant 0.000";
  text.replace(text.find(from2), from2.size(), "term: turn Triangle 0 1 2");
  path = WriteTemp("bad_output.fll", text);
  msg = ExpectInvalid(path);
  EXPECT_NE(msg.find("Constant"), std::string::npos) << msg;
}

TEST(ControllerFuzzyRuleBase, UserFileWithoutRecompiling) {
  // A user rule base that always goes forward: same interface, different behaviour.
  std::string text = EmbeddedFll();
  for (std::size_t p;
       (p = text.find("left is backward and right is backward")) != std::string::npos;) {
    text.replace(p, 38, "left is forward and right is forward");
  }
  const std::string path = WriteTemp("forward_only.fll", text);
  const RuleBase rules{text, "'" + path + "'", false};
  auto user = MakeMotionController(ControllerKind::kFuzzy, MotionLimits{}, &rules);
  // Target straight behind: shipped goes backward, the user's goes forward (turning).
  const Pose2 robot{0, 0, 0}, target{-0.3, 0.0, 0.0};
  const WheelCommand a = Shipped()->Drive(robot, target);
  const WheelCommand b = user->Drive(robot, target);
  EXPECT_LT(a.left_mps + a.right_mps, 0.0);
  EXPECT_GT(b.left_mps + b.right_mps, 0.0);
}

TEST(ControllerFuzzyRuleBase, MatlabFisThroughTheImporter) {
  // Export the shipped engine as .fis with fuzzylite and load it back through FisImporter.
  std::unique_ptr<fl::Engine> e(fl::FllImporter().fromString(EmbeddedFll()));
  const std::string path = WriteTemp("shipped.fis", fl::FisExporter().toString(e.get()));
  auto fis = FromFile(path);
  auto fll = Shipped();
  for (double tr = -170.0; tr < 180.0; tr += 37.0) {
    for (double tt = -175.0; tt < 180.0; tt += 41.0) {
      for (double d : {0.5, 40.0}) {
        const FuzzyDetail a = fis->EvaluateInputs({d, tr, tt});
        const FuzzyDetail b = fll->EvaluateInputs({d, tr, tt});
        EXPECT_NEAR(a.blended.left, b.blended.left, 1e-6);
        EXPECT_NEAR(a.blended.right, b.blended.right, 1e-6);
      }
    }
  }
}

// Posture-aware: with the target behind, back in when that arrives facing the desired
// heading (|theta_r| <= 90), turn round and drive in when the desired heading is opposite.
TEST(ControllerFuzzyBlend, TargetBehindIsApproachedInTheDirectionOfTheSmallerFinalTurn) {
  auto c = Shipped();
  for (double tr = -90.0; tr <= 90.0; tr += 10.0) {    // desired heading near the current
    for (double tt = 140.0; tt <= 180.0; tt += 5.0) {  // target behind: |bearing| >= 140
      for (double sign : {-1.0, 1.0}) {
        const FuzzyDetail r = c->EvaluateInputs({50.0, tr, WrapDegrees(sign * tt)});
        EXPECT_GT(r.weight[1], r.weight[0]) << "theta_r " << tr << " bearing " << sign * tt;
        EXPECT_LT(r.blended.left + r.blended.right, 0.0);  // net motion is backwards
      }
    }
  }
  for (double tr = 150.0; tr <= 210.0; tr += 10.0) {  // desired heading opposite
    for (double tt = 150.0; tt <= 175.0; tt += 5.0) {
      const FuzzyDetail r = c->EvaluateInputs({50.0, WrapDegrees(tr), tt});
      EXPECT_GT(r.weight[0], r.weight[1]) << "theta_r " << tr << " bearing " << tt;
    }
  }
  for (double tr = -180.0; tr < 180.0; tr += 10.0) {
    for (double tt = -60.0; tt <= 60.0; tt += 10.0) {  // target ahead: Forward only
      const FuzzyDetail r = c->EvaluateInputs({50.0, tr, tt});
      EXPECT_NEAR(r.weight[0], 1.0, 1e-12) << "theta_r " << tr << " bearing " << tt;
    }
  }
  // Through the SI interface: robot facing +x, target 40 cm straight behind it.
  const WheelCommand w = c->Drive({0.1, 0.2, 0.0}, {-0.3, 0.2, 0.0});
  EXPECT_NEAR(w.left_mps, -0.34, 1e-9);
  EXPECT_NEAR(w.right_mps, -0.34, 1e-9);
}

TEST(ControllerFuzzyBlend, NearTheTargetItOnlyTurns) {
  auto c = Shipped();
  const FuzzyDetail r = c->EvaluateInputs({0.5, 40.0, -100.0});
  EXPECT_NEAR(r.blended.left, 0.2 * 40.0, 1e-9);  // TurnControl(theta_r=40, 0)
  EXPECT_NEAR(r.blended.right, -0.2 * 40.0, 1e-9);
  const FuzzyDetail z = c->EvaluateInputs({0.5, 0.0, 0.0});  // at the posture: no rule fires
  EXPECT_EQ(z.blended.left, 0.0);
  EXPECT_EQ(z.blended.right, 0.0);
}

// Largest change of either wheel between neighbouring inputs.
double Jump(const FuzzyDetail& a, const FuzzyDetail& b) {
  return std::max(std::abs(a.blended.left - b.blended.left),
                  std::abs(a.blended.right - b.blended.right));
}

TEST(ControllerFuzzyBlend, CommandsAreContinuousAcrossRuleBoundaries) {
  auto c = Shipped();
  const double step = 0.25;  // degrees
  double worst_smooth = 0.0, worst_all = 0.0;
  auto scan = [&](double d, bool vary_r, double fixed) {
    auto at = [&](double a) {
      return vary_r ? c->EvaluateInputs({d, WrapDegrees(a), fixed})
                    : c->EvaluateInputs({d, fixed, WrapDegrees(a)});
    };
    FuzzyDetail prev = at(-180.0);
    for (double a = -180.0 + step; a <= 180.0 + 1e-9; a += step) {  // includes the wrap
      const FuzzyDetail cur = at(a);
      const double j = Jump(prev, cur);
      worst_all = std::max(worst_all, j);
      // The one inherent discontinuity: near the target the turn error flips sign at
      // theta_r = 180 (turn left or right).
      const double tr = vary_r ? WrapDegrees(a) : fixed;
      const bool turn_flip = d < 1.75 && std::abs(tr) > 180.0 - 2 * step;
      // The other: a U-turn (Forward with the target dead behind, desired heading
      // opposite) goes left or right as theta_t wraps through 180.
      const double tt = vary_r ? fixed : WrapDegrees(a);
      const bool u_turn = d > 1.7 && std::abs(tt) > 180.0 - 2 * step && std::abs(tr) > 90.0;
      if (!turn_flip && !u_turn) worst_smooth = std::max(worst_smooth, j);
      prev = cur;
    }
  };
  for (double d : {0.5, 1.725, 3.0, 30.0, 100.0}) {
    for (double fixed = -180.0 + 3.75; fixed < 180.0; fixed += 15.0) {
      scan(d, true, fixed);
      scan(d, false, fixed);
    }
  }
  // Across the Near/Far band (1.70-1.75 cm) in 0.001 cm steps.
  for (double tr = -170.0; tr < 180.0; tr += 20.0) {
    for (double tt = -175.0; tt < 180.0; tt += 25.0) {
      FuzzyDetail prev = c->EvaluateInputs({1.65, tr, tt});
      for (double d = 1.651; d < 1.8; d += 0.001) {
        const FuzzyDetail cur = c->EvaluateInputs({d, tr, tt});
        worst_smooth = std::max(worst_smooth, Jump(prev, cur));
        prev = cur;
      }
    }
  }
  std::printf("[ continuity ] worst jump per step: %.3f cm/s (off the turn flip), %.3f overall\n",
              worst_smooth, worst_all);
  EXPECT_LT(worst_smooth, 3.0);  // per 0.25 deg or 0.001 cm step
  EXPECT_LT(worst_all, 80.0);    // the turn flip: at most 2 * 0.2 * 180 cm/s
}

}  // namespace
}  // namespace sb::controller
