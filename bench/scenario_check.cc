#include "bench/scenario_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/angle.h"
#include "io/scenario_io.h"
#include "sim/sim.h"

namespace sb::bench {

ScenarioProbe::ScenarioProbe(const Expectations& e, const FieldGeometry& field,
                             const RobotParams& robot)
    : e_(e), field_(field), robot_(robot), reach_times_(e.reach.size()) {}

void ScenarioProbe::OnFrame(const FrameInfo& info) {
  const WorldState& w = *info.truth;
  for (std::size_t i = 0; i < e_.reach.size(); ++i) {
    if (reach_times_[i]) continue;
    const match::PoseWithin& p = e_.reach[i];
    const Pose2& q = w.robot(p.robot).pose;
    const bool pos_ok = std::hypot(q.x - p.pose.x, q.y - p.pose.y) <= p.tol_m;
    const bool head_ok =
        !p.check_heading || std::fabs(WrapAngle(q.theta - p.pose.theta)) <= p.tol_rad;
    if (pos_ok && head_ok && info.time_s <= p.s + 1e-9) reach_times_[i] = info.time_s;
  }
  // Containment: a robot's centre is at least half its side from every wall (a
  // square touching a wall face-on); 2 mm of penetration is allowed for contact slop.
  const double margin = 0.5 * robot_.size_m - 0.002;
  for (int i = 0; i < kNumRobots && inside_; ++i) {
    const RobotState& r = w.robots[i];
    if (!r.active) continue;
    if (!std::isfinite(r.pose.x) || !std::isfinite(r.pose.y) ||
        !sim::InsidePitch(field_, {r.pose.x, r.pose.y}, margin)) {
      inside_ = false;
      std::ostringstream s;
      s << io::RobotName(RobotAt(i)) << " at (" << r.pose.x << ", " << r.pose.y
        << ") t=" << info.time_s;
      outside_detail_ = s.str();
    }
  }
  for (int i = 0; i < kNumRobots; ++i) {
    for (int k = i + 1; k < kNumRobots; ++k) {
      if (!w.robots[i].active || !w.robots[k].active) continue;
      const double d = match::RobotPenetration(w.robots[i].pose, w.robots[k].pose, robot_.size_m);
      max_overlap_m_ = std::max(max_overlap_m_, d);
      if (d >= -0.002 && !contact_s_) contact_s_ = info.time_s;
    }
  }
  // Faults: frames until the ball is measured again after each blind spell (injected
  // burst or occlusion), and from a light step or camera bump on.
  const bool blind = info.burst_dropped || info.occluded;
  if (info.burst_dropped && !in_burst_) ++bursts_;
  in_burst_ = info.burst_dropped;
  if (blind) {
    if (!in_gap_) ++gaps_;
    in_gap_ = true;
    if (waiting_) worst_reacquire_ = std::max(worst_reacquire_, *waiting_);
    waiting_.reset();  // a new spell before re-acquiring: counted from its end
  } else {
    if (in_gap_ || info.camera_step) waiting_ = 0;
    in_gap_ = false;
    if (waiting_) {
      if (info.ball_measured) {
        worst_reacquire_ = std::max(worst_reacquire_, *waiting_);
        waiting_.reset();
      } else {
        ++*waiting_;
      }
    }
  }
  if (info.camera_step) ++camera_steps_;
  if (info.ball_coasting) ++coasting_;
  if (info.occluded) {
    ++occluded_;
    if (info.ball_measured) ++occluded_measured_;
    if (!info.ball_coasting) ++occluded_not_coasting_;
  }
  const double vmax = robot_.max_wheel_speed_mps;
  for (const WheelCommand& c : info.commands) {
    for (double v : {c.left_mps, c.right_mps}) {
      if (!std::isfinite(v) || std::fabs(v) > vmax + 1e-9) ++over_limit_;
      if (std::isfinite(v)) max_cmd_ = std::max(max_cmd_, std::fabs(v));
    }
  }
  for (int i = 0; i < kNumRobots; ++i) {
    if (info.slipping[i] && w.robots[i].active) ++slip_frames_;
    if (!info.removed[i]) continue;
    if (!removed_at_[i]) {
      removed_at_[i] = true;  // removed during the ticks after this frame
      ++removed_;
    } else if (w.robots[i].active || info.robots_measured[i]) {
      ++removed_seen_;
    }
  }
  if (info.latency_spike_ms > 0) ++spike_frames_;
  for (int i = 0; i < kNumRobots; ++i) {
    if (!info.battery_out[i]) continue;
    const Vec2 p{w.robots[i].pose.x, w.robots[i].pose.y};
    if (!battery_at_[i]) {
      battery_at_[i] = p;
      ++batteries_out_;
    }
    battery_moved_m_ = std::max(battery_moved_m_, Norm(p - *battery_at_[i]));
  }
  if (const std::optional<int> who = touch_.OnFrame(w)) {
    auto& t = touch_s_[static_cast<int>(RobotAt(*who).team)];
    if (!t) t = info.time_s;
  }
}

void ScenarioProbe::OnRestart(double time_s, bool kickoff) {
  if (!kickoff && !free_ball_s_) free_ball_s_ = time_s;
  touch_.Reset();
}

std::string ChecksText(const ScenarioOutcome& o) {
  std::ostringstream out;
  for (const auto& ch : o.checks) {
    out << "    " << (ch.passed ? "ok   " : "FAIL ") << ch.name << ": " << ch.measured << "\n";
  }
  return out.str();
}

ScenarioOutcome Evaluate(const Scenario& s, const MatchResult& r, const ScenarioProbe& probe) {
  ScenarioOutcome out;
  out.name = s.name;
  out.controller =
      s.test_team == TeamColor::kYellow ? s.options.yellow_controller : s.options.blue_controller;
  const Expectations& e = s.expect;
  auto fmt = [](double v) {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(3);
    o << v;
    return o.str();
  };
  auto first_goal = [&](TeamColor t) -> std::optional<double> {
    for (const auto& g : r.goals) {
      if (g.scorer == t) return g.time_s;
    }
    return std::nullopt;
  };
  auto team_result = [&](TeamColor t) -> const match::TeamResult& {
    return r.home.color == t ? r.home : r.away;
  };
  if (e.goal_within) {
    const auto g = first_goal(e.goal_within->team);
    out.checks.push_back({"goal_within_s", g && *g <= e.goal_within->s,
                          std::string(TeamName(e.goal_within->team)) + " first goal " +
                              (g ? "at " + fmt(*g) + " s" : "never") + " (limit " +
                              fmt(e.goal_within->s) + " s)"});
  }
  if (e.shot_within) {
    const auto& t = team_result(e.shot_within->team);
    const bool ok = t.time_to_first_shot_s && *t.time_to_first_shot_s <= e.shot_within->s;
    out.checks.push_back(
        {"shot_within_s", ok,
         std::string(TeamName(e.shot_within->team)) + " first shot " +
             (t.time_to_first_shot_s ? "at " + fmt(*t.time_to_first_shot_s) + " s" : "never") +
             " (limit " + fmt(e.shot_within->s) + " s)"});
  }
  if (e.touch_within) {
    const auto& t = probe.first_touch_s()[static_cast<int>(e.touch_within->team)];
    out.checks.push_back({"touch_within_s", t && *t <= e.touch_within->s,
                          std::string(TeamName(e.touch_within->team)) + " first touch " +
                              (t ? "at " + fmt(*t) + " s" : "never") + " (limit " +
                              fmt(e.touch_within->s) + " s)"});
  }
  if (e.no_goal) {
    out.checks.push_back({"no_goal", r.goals.empty(),
                          std::to_string(r.goals.size()) + " goals" +
                              (r.goals.empty() ? ""
                                               : " (first at " + fmt(r.goals[0].time_s) + " s by " +
                                                     TeamName(r.goals[0].scorer) + ")")});
  }
  if (e.no_goal_against) {
    const auto g = first_goal(Opponent(*e.no_goal_against));
    out.checks.push_back({"no_goal_against", !g,
                          std::string(TeamName(*e.no_goal_against)) + " conceded " +
                              (g ? "at " + fmt(*g) + " s" : "nothing")});
  }
  if (e.ball_error_mm_p95_below) {
    const bool ok = r.vision.ball_mm.n > 0 && r.vision.ball_mm.p95 < *e.ball_error_mm_p95_below;
    out.checks.push_back({"ball_error_mm_p95_below", ok,
                          "p95 " + fmt(r.vision.ball_mm.p95) + " mm over " +
                              std::to_string(r.vision.ball_mm.n) + " frames (limit " +
                              fmt(*e.ball_error_mm_p95_below) + ")"});
  }
  if (e.predictor_error_mm_p95_below) {
    const bool ok = r.predictor_mm.n > 0 && r.predictor_mm.p95 < *e.predictor_error_mm_p95_below;
    out.checks.push_back({"predictor_error_mm_p95_below", ok,
                          "p95 " + fmt(r.predictor_mm.p95) + " mm (limit " +
                              fmt(*e.predictor_error_mm_p95_below) + ")"});
  }
  if (e.ball_found_rate_above) {
    out.checks.push_back({"ball_found_rate_above",
                          r.vision.ball_found_rate > *e.ball_found_rate_above,
                          "found in " + fmt(100.0 * r.vision.ball_found_rate) + " % of frames"});
  }
  if (e.free_ball_within_s) {
    const auto f = probe.first_free_ball_s();
    out.checks.push_back(
        {"free_ball_within_s", f && *f <= *e.free_ball_within_s,
         "first free ball " + (f ? "at " + fmt(*f) + " s" : std::string("never"))});
  }
  for (std::size_t i = 0; i < e.reach.size(); ++i) {
    const auto& t = probe.reach_times()[i];
    out.checks.push_back(
        {"robot_reaches_pose_within_s", t.has_value(),
         io::RobotName(e.reach[i].robot) + " reached the pose " +
             (t ? "at " + fmt(*t) + " s" : "not within " + fmt(e.reach[i].s) + " s")});
  }
  if (e.robot_contact_within_s) {
    const auto t = probe.first_contact_s();
    out.checks.push_back({"robot_contact_within_s", t && *t <= *e.robot_contact_within_s,
                          "first contact " + (t ? "at " + fmt(*t) + " s" : std::string("never")) +
                              " (limit " + fmt(*e.robot_contact_within_s) + " s)"});
  }
  if (e.robot_overlap_mm_below) {
    const double mm = 1e3 * probe.max_overlap_m();
    out.checks.push_back({"robot_overlap_mm_below", mm < *e.robot_overlap_mm_below,
                          "deepest overlap " + fmt(mm) + " mm (negative: a gap; limit " +
                              fmt(*e.robot_overlap_mm_below) + ")"});
  }
  if (e.reacquire_within_frames) {
    const int worst = probe.worst_reacquire_frames();
    const int gaps = probe.gaps() + probe.camera_steps();
    out.checks.push_back(
        {"reacquire_within_frames", gaps > 0 && worst <= *e.reacquire_within_frames,
         std::to_string(probe.gaps()) + " blind spells (" + std::to_string(probe.bursts()) +
             " drop bursts), " + std::to_string(probe.camera_steps()) +
             " camera steps; ball measured again " + std::to_string(worst) +
             " frames after one at most (limit " + std::to_string(*e.reacquire_within_frames) +
             ")"});
  }
  if (e.coasting_frames_above) {
    out.checks.push_back(
        {"coasting_frames_above", probe.coasting_frames() > *e.coasting_frames_above,
         "the ball predictor coasted " + std::to_string(probe.coasting_frames()) +
             " frames (more than " + std::to_string(*e.coasting_frames_above) + " wanted)"});
  }
  if (e.coasts_while_occluded) {
    const bool ok = probe.occluded_frames() > 0 && probe.occluded_measured() == 0 &&
                    probe.occluded_not_coasting() == 0;
    out.checks.push_back(
        {"coasts_while_occluded", ok,
         std::to_string(probe.occluded_frames()) + " occluded frames: ball measured in " +
             std::to_string(probe.occluded_measured()) + ", predictor not coasting in " +
             std::to_string(probe.occluded_not_coasting())});
  }
  if (e.wheel_commands_within_limits) {
    out.checks.push_back({"wheel_commands_within_limits", probe.commands_over_limit() == 0,
                          std::to_string(probe.commands_over_limit()) +
                              " wheel commands over the limit, largest " +
                              fmt(probe.max_command_mps()) + " m/s"});
  }
  if (e.removed_robots_gone) {
    out.checks.push_back(
        {"removed_robots_gone", probe.robots_removed() > 0 && probe.removed_seen_frames() == 0,
         std::to_string(probe.robots_removed()) + " robots removed, on the pitch or seen in " +
             std::to_string(probe.removed_seen_frames()) + " frames after"});
  }
  if (e.slip_frames_above) {
    out.checks.push_back({"slip_frames_above", probe.slip_frames() > *e.slip_frames_above,
                          std::to_string(probe.slip_frames()) + " robot-frames of wheel slip"});
  }
  if (e.latency_spike_frames_above) {
    out.checks.push_back(
        {"latency_spike_frames_above", probe.latency_spike_frames() > *e.latency_spike_frames_above,
         std::to_string(probe.latency_spike_frames()) + " frames with a latency spike"});
  }
  if (e.battery_out_moves_below_m) {
    const double m = probe.battery_out_moved_m();
    out.checks.push_back(
        {"battery_out_moves_below_m", probe.batteries_out() > 0 && m < *e.battery_out_moves_below_m,
         std::to_string(probe.batteries_out()) + " batteries out, farthest moved after " + fmt(m) +
             " m (limit " + fmt(*e.battery_out_moves_below_m) + ")"});
  }
  if (e.robots_stay_inside) {
    out.checks.push_back({"robots_stay_inside", probe.robots_inside(),
                          probe.robots_inside() ? "all inside" : probe.outside_detail()});
  }
  // The containment invariant must hold whatever the controller; only the
  // behavioural checks are inverted for an expected failure.
  out.expectations_met = true;
  bool invariants = true;
  for (const auto& c : out.checks) {
    if (c.name == "robots_stay_inside") {
      invariants = invariants && c.passed;
    } else {
      out.expectations_met = out.expectations_met && c.passed;
    }
  }
  for (const auto& c : s.expect_fail_with) {
    if (c == out.controller) out.expected_failure = true;
  }
  out.passed = invariants && (out.expected_failure ? !out.expectations_met : out.expectations_met);
  return out;
}

}  // namespace sb::bench
