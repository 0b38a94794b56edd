// Closed loop on the paper's kinematic model (eq. 1): 1000 random start postures.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "common/stats.h"
#include "controller/kinematic.h"
#include "controller/motion.h"

namespace sb::controller {
namespace {

constexpr int kStarts = 1000;
constexpr std::uint64_t kSeed = 20261213;

struct Summary {
  int reached = 0, stayed = 0, position_first_off = 0, used_backward = 0;
  std::vector<double> times;
};

Summary RunAll(const MotionController& c) {
  Summary s;
  const auto starts = RandomStarts(kStarts, kSeed);
  const KinematicConfig k;
  for (const auto& st : starts) {
    const PostureRun r = RunToPosture(c, st.start, st.target, k);
    if (r.reached) {
      ++s.reached;
      s.times.push_back(r.time_s);
      if (r.final_dist_m < k.pos_tol_m && r.final_err_deg < k.ang_tol_deg) ++s.stayed;  // sanity
    }
    if (r.position_reached && r.heading_err_at_position_deg > k.ang_tol_deg) {
      ++s.position_first_off;
    }
    if (r.max_backward_mps > 0.05) ++s.used_backward;
  }
  return s;
}

void Print(const char* name, const Summary& s) {
  std::printf(
      "[ posture ] %-12s reached %4d/%d  stayed %4d  median %.3f s  p90 %.3f s  max %.3f s  "
      "position-before-heading %4d  drove backward %4d\n",
      name, s.reached, kStarts, s.stayed, Quantile(s.times, 0.5), Quantile(s.times, 0.9),
      Quantile(s.times, 1.0), s.position_first_off, s.used_backward);
}

TEST(ControllerPosture, BothReachEveryRandomStartAndReportTimeToPosture) {
  const auto fuzzy = MakeMotionController(ControllerKind::kFuzzy, MotionLimits{});
  const auto prop = MakeMotionController(ControllerKind::kProportional, MotionLimits{});
  const Summary f = RunAll(*fuzzy);
  const Summary p = RunAll(*prop);
  Print("fuzzy", f);
  Print("proportional", p);
  const double fm = Quantile(f.times, 0.5), pm = Quantile(p.times, 0.5);
  std::printf(
      "[ posture ] fuzzy median is %.1f%% %s than proportional; p90 %.1f%% %s\n",
      100.0 * std::abs(pm - fm) / pm, fm < pm ? "faster" : "slower",
      100.0 * std::abs(Quantile(p.times, 0.9) - Quantile(f.times, 0.9)) / Quantile(p.times, 0.9),
      Quantile(f.times, 0.9) < Quantile(p.times, 0.9) ? "faster" : "slower");
  // Fuzzy: every start, within 2 cm and 5 degrees, and it stays there.
  EXPECT_EQ(f.reached, kStarts);
  EXPECT_EQ(f.stayed, f.reached);
  // It uses the backward sub-controller on a good share of the starts (target behind).
  // Backing in is chosen when the target is behind and the desired heading is near the
  // current one (about a quarter of targets behind x half of headings).
  EXPECT_GT(f.used_backward, kStarts / 10);
  // Proportional: reaches the position, but mostly with the wrong heading there, so it needs
  // the extra turn; it never drives backwards.
  EXPECT_EQ(p.reached, kStarts);
  EXPECT_GT(p.position_first_off, kStarts * 8 / 10);
  EXPECT_EQ(p.used_backward, 0);
}

}  // namespace
}  // namespace sb::controller
