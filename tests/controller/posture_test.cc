// Closed loop on the paper's kinematic model (eq. 1): 1000 random start postures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/angle.h"
#include "common/stats.h"
#include "controller/kinematic.h"
#include "controller/motion.h"

namespace sb::controller {
namespace {

constexpr int kStarts = 1000;
constexpr std::uint64_t kSeed = 20261213;
constexpr double kSettleS = 1.0;  // the success rule: within tolerance for 1 s ...
constexpr double kHoldS = 2.0;    // ... and here it must stay so for 2 s more

// One sample of the test's own trajectory: errors to the target.
struct Sample {
  double t_s = 0.0;
  double dist_m = 0.0;
  double err_deg = 0.0;
};

// Eq. (1) integrated here, on its own, not with RunToPosture's loop (which stops at the
// settle, so its final pose cannot show whether the robot stays): each command held for T
// moves the unicycle exactly along an arc, sampled every dt_s, for until_s.
std::vector<Sample> Trajectory(const MotionController& c, Pose2 p, const Pose2& target,
                               const KinematicConfig& k, double until_s) {
  std::vector<Sample> out;
  const int steps = static_cast<int>(std::lround(k.period_s / k.dt_s));
  for (double t0 = 0.0; t0 < until_s; t0 += k.period_s) {
    const WheelCommand w = c.Drive(p, target);
    const double vl = std::clamp(w.left_mps, -k.max_wheel_mps, k.max_wheel_mps);
    const double vr = std::clamp(w.right_mps, -k.max_wheel_mps, k.max_wheel_mps);
    const double v = 0.5 * (vl + vr), om = (vr - vl) / k.track_m;
    Pose2 q = p;
    for (int s = 1; s <= steps; ++s) {
      const double tau = s * k.dt_s, th = p.theta + om * tau;
      if (std::abs(om) > 1e-12) {
        q.x = p.x + v / om * (std::sin(th) - std::sin(p.theta));
        q.y = p.y - v / om * (std::cos(th) - std::cos(p.theta));
      } else {
        q.x = p.x + v * tau * std::cos(p.theta);
        q.y = p.y + v * tau * std::sin(p.theta);
      }
      q.theta = WrapAngle(th);
      out.push_back({t0 + tau, std::hypot(target.x - q.x, target.y - q.y),
                     std::abs(RadToDeg(WrapAngle(target.theta - q.theta)))});
    }
    p = q;
  }
  return out;
}

struct Summary {
  int reached = 0, stayed = 0, position_first_off = 0, used_backward = 0;
  std::vector<double> times;
  double worst_dist_m = 0.0, worst_err_deg = 0.0;  // after time-to-posture, over settle + hold
  double worst_start_gap_s = 0.0;  // |own start of the final stretch - RunToPosture's|
};

Summary RunAll(const MotionController& c) {
  Summary s;
  const auto starts = RandomStarts(kStarts, kSeed);
  const KinematicConfig k;
  for (const auto& st : starts) {
    const PostureRun r = RunToPosture(c, st.start, st.target, k, kSettleS);
    if (r.reached) {
      ++s.reached;
      s.times.push_back(r.time_s);
      // Stayed: on the test's own trajectory, the stretch within tolerance that starts at
      // RunToPosture's time-to-posture (the two integrations agree to well under a period)
      // lasts the settle and the hold.
      const double until = r.time_s + kSettleS + kHoldS;
      double start = -1.0, worst_d = 0.0, worst_e = 0.0;
      for (const Sample& x : Trajectory(c, st.start, st.target, k, until)) {
        const bool inside = x.dist_m < k.pos_tol_m && x.err_deg < k.ang_tol_deg;
        if (!inside) start = -1.0;
        if (inside && start < 0.0) start = x.t_s;
        if (x.t_s > r.time_s + k.period_s) {
          worst_d = std::max(worst_d, x.dist_m);
          worst_e = std::max(worst_e, x.err_deg);
        }
      }
      const double gap = start < 0.0 ? until : std::abs(start - r.time_s);
      s.worst_start_gap_s = std::max(s.worst_start_gap_s, gap);
      s.worst_dist_m = std::max(s.worst_dist_m, worst_d);
      s.worst_err_deg = std::max(s.worst_err_deg, worst_e);
      if (start >= 0.0 && gap < k.period_s) ++s.stayed;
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
      "position-before-heading %4d  drove backward %4d\n"
      "[ posture ] %-12s after reaching: worst %.1f mm, %.2f deg; own start of the final stretch "
      "within %.4f s\n",
      name, s.reached, kStarts, s.stayed, Quantile(s.times, 0.5), Quantile(s.times, 0.9),
      Quantile(s.times, 1.0), s.position_first_off, s.used_backward, name, 1e3 * s.worst_dist_m,
      s.worst_err_deg, s.worst_start_gap_s);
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
  // Fuzzy: every start, within 2 cm and 5 degrees, and it stays there (checked 2 s past the
  // 1 s settle on the test's own integration of eq. 1).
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
