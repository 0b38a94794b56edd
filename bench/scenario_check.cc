#include "bench/scenario_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/angle.h"
#include "io/scenario_io.h"
#include "sim/sim.h"

namespace sb::bench {

ScenarioProbe::ScenarioProbe(const Expectations& e, const FieldGeometry& field,
                             const RobotParams& robot)
    : e_(e), field_(field), robot_(robot), reach_times_(e.reach.size()) {}

void ScenarioProbe::OnFrame(const FrameInfo& info) {
  const WorldState& w = *info.truth;
  const std::optional<int> who = touch_.OnFrame(w);
  if (who) {
    auto& t = touch_s_[static_cast<int>(RobotAt(*who).team)];
    if (!t) t = info.time_s;
  }
  for (std::size_t i = 0; i < e_.reach.size(); ++i) {
    if (reach_times_[i]) continue;
    const match::PoseWithin& p = e_.reach[i];
    const Pose2& q = w.robot(p.robot).pose;
    const bool pos_ok = std::hypot(q.x - p.pose.x, q.y - p.pose.y) <= p.tol_m;
    const bool head_ok =
        !p.check_heading || std::fabs(WrapAngle(q.theta - p.pose.theta)) <= p.tol_rad;
    if (pos_ok && head_ok) reach_times_[i] = info.time_s;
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
  if (info.ball_coasting) {
    ++coasting_;
    // No predictor can know a touch it did not see: the rest of this blind spell is left
    // out of the coasting error.
    touched_blind_ = touched_blind_ || who.has_value();
    if (!touched_blind_)
      coasting_err_mm_.push_back(1e3 * Norm(info.ball_estimate.pos - w.ball.pos));
  } else {
    touched_blind_ = false;
  }
  if (info.occluded) {
    ++occluded_;
    if (info.ball_measured) ++occluded_measured_;
    if (!info.ball_coasting) ++occluded_not_coasting_;
  }
  for (int i = 0; i < kNumRobots; ++i) {
    if (!info.removed[i]) continue;
    if (!removed_at_[i]) {
      removed_at_[i] = true;  // removed during the ticks after this frame
      ++removed_;
    } else if (w.robots[i].active || info.robots_measured[i]) {
      ++removed_seen_;
    }
  }
  for (int i = 0; i < kNumRobots; ++i) {
    if (!info.battery_out[i]) continue;
    const Vec2 p{w.robots[i].pose.x, w.robots[i].pose.y};
    if (!battery_at_[i]) {
      battery_at_[i] = p;
      ++batteries_out_;
    }
    battery_moved_m_ = std::max(battery_moved_m_, Norm(p - *battery_at_[i]));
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
  auto add = [&](const std::string& name, bool passed, const std::string& measured,
                 std::optional<double> value, const std::string& unit) {
    out.checks.push_back({name, passed, measured, value, unit});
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
  // "<team> first <what> at T s (limit L s)": the time checks.
  auto within = [&](const std::string& name, const match::TeamWithin& w, const char* what,
                    std::optional<double> t) {
    add(name, t && *t <= w.s,
        std::string(TeamName(w.team)) + " first " + what + " " +
            (t ? "at " + fmt(*t) + " s" : "never") + " (limit " + fmt(w.s) + " s)",
        t, "s");
  };
  if (e.goal_within) {
    within("goal_within_s", *e.goal_within, "goal", first_goal(e.goal_within->team));
  }
  if (e.shot_within) {
    within("shot_within_s", *e.shot_within, "shot",
           team_result(e.shot_within->team).time_to_first_shot_s);
  }
  if (e.touch_within) {
    within("touch_within_s", *e.touch_within, "touch",
           probe.first_touch_s()[static_cast<int>(e.touch_within->team)]);
  }
  if (e.no_goal) {
    add("no_goal", r.goals.empty(),
        std::to_string(r.goals.size()) + " goals" +
            (r.goals.empty() ? ""
                             : " (first at " + fmt(r.goals[0].time_s) + " s by " +
                                   TeamName(r.goals[0].scorer) + ")"),
        static_cast<double>(r.goals.size()), "goals");
  }
  if (e.no_goal_against) {
    const auto g = first_goal(Opponent(*e.no_goal_against));
    add("no_goal_against", !g,
        std::string(TeamName(*e.no_goal_against)) + " conceded " +
            (g ? "at " + fmt(*g) + " s" : "nothing"),
        g, "s");
  }
  if (e.ball_error_mm_p95_below) {
    const bool ok = r.vision.ball_mm.n > 0 && r.vision.ball_mm.p95 < *e.ball_error_mm_p95_below;
    add("ball_error_mm_p95_below", ok,
        "p95 " + fmt(r.vision.ball_mm.p95) + " mm over " + std::to_string(r.vision.ball_mm.n) +
            " frames (limit " + fmt(*e.ball_error_mm_p95_below) + ")",
        r.vision.ball_mm.p95, "mm");
  }
  if (e.predictor_error_mm_p95_below) {
    const bool ok = r.predictor_mm.n > 0 && r.predictor_mm.p95 < *e.predictor_error_mm_p95_below;
    add("predictor_error_mm_p95_below", ok,
        "p95 " + fmt(r.predictor_mm.p95) + " mm (limit " + fmt(*e.predictor_error_mm_p95_below) +
            ")",
        r.predictor_mm.p95, "mm");
  }
  if (e.ball_found_rate_above) {
    add("ball_found_rate_above", r.vision.ball_found_rate > *e.ball_found_rate_above,
        "found in " + fmt(100.0 * r.vision.ball_found_rate) + " % of frames (limit " +
            fmt(100.0 * *e.ball_found_rate_above) + " %)",
        r.vision.ball_found_rate, "");
  }
  if (e.free_ball_within_s) {
    const auto f = probe.first_free_ball_s();
    add("free_ball_within_s", f && *f <= *e.free_ball_within_s,
        "first free ball " + (f ? "at " + fmt(*f) + " s" : std::string("never")) + " (limit " +
            fmt(*e.free_ball_within_s) + " s)",
        f, "s");
  }
  for (std::size_t i = 0; i < e.reach.size(); ++i) {
    const auto& t = probe.reach_times()[i];
    // Named as match::CheckNames names them (".1", ".2", ... when several).
    const std::string name = "robot_reaches_pose_within_s" +
                             (e.reach.size() == 1 ? std::string() : "." + std::to_string(i + 1));
    add(name, t && *t <= e.reach[i].s + 1e-9,
        io::RobotName(e.reach[i].robot) + " reached the pose " +
            (t ? "at " + fmt(*t) + " s" : "never") + " (limit " + fmt(e.reach[i].s) + " s)",
        t, "s");
  }
  if (e.robot_contact_within_s) {
    const auto t = probe.first_contact_s();
    add("robot_contact_within_s", t && *t <= *e.robot_contact_within_s,
        "first contact " + (t ? "at " + fmt(*t) + " s" : std::string("never")) + " (limit " +
            fmt(*e.robot_contact_within_s) + " s)",
        t, "s");
  }
  if (e.robot_overlap_mm_below) {
    const double mm = 1e3 * probe.max_overlap_m();
    add("robot_overlap_mm_below", mm < *e.robot_overlap_mm_below,
        "deepest overlap " + fmt(mm) + " mm (negative: a gap; limit " +
            fmt(*e.robot_overlap_mm_below) + ")",
        mm, "mm");
  }
  if (e.reacquire_within_frames) {
    const int worst = probe.worst_reacquire_frames();
    const int gaps = probe.gaps() + probe.camera_steps();
    add("reacquire_within_frames", gaps > 0 && worst <= *e.reacquire_within_frames,
        std::to_string(probe.gaps()) + " blind spells (" + std::to_string(probe.bursts()) +
            " drop bursts), " + std::to_string(probe.camera_steps()) +
            " camera steps; ball measured again " + std::to_string(worst) +
            " frames after one at most (limit " + std::to_string(*e.reacquire_within_frames) + ")",
        gaps > 0 ? std::optional<double>(worst) : std::nullopt, "frames");
  }
  if (e.coasting_frames_above) {
    add("coasting_frames_above", probe.coasting_frames() > *e.coasting_frames_above,
        "the ball predictor coasted " + std::to_string(probe.coasting_frames()) +
            " frames (more than " + std::to_string(*e.coasting_frames_above) + " wanted)",
        probe.coasting_frames(), "frames");
  }
  if (e.coasting_error_mm_p95_below) {
    const std::vector<double>& err = probe.coasting_errors_mm();
    const std::optional<double> p95 =
        err.empty() ? std::nullopt : std::optional<double>(Quantile(err, 0.95));
    add("coasting_error_mm_p95_below", p95 && *p95 < *e.coasting_error_mm_p95_below,
        "ball estimate error while coasting: p95 " + (p95 ? fmt(*p95) + " mm" : "-") + " over " +
            std::to_string(err.size()) + " frames (limit " + fmt(*e.coasting_error_mm_p95_below) +
            ")",
        p95, "mm");
  }
  if (e.coasts_while_occluded) {
    const int bad = probe.occluded_measured() + probe.occluded_not_coasting();
    add("coasts_while_occluded", probe.occluded_frames() > 0 && bad == 0,
        std::to_string(probe.occluded_frames()) + " occluded frames: ball measured in " +
            std::to_string(probe.occluded_measured()) + ", predictor not coasting in " +
            std::to_string(probe.occluded_not_coasting()),
        probe.occluded_frames() > 0 ? std::optional<double>(bad) : std::nullopt, "frames");
  }
  if (e.removed_robots_gone) {
    add("removed_robots_gone", probe.robots_removed() > 0 && probe.removed_seen_frames() == 0,
        std::to_string(probe.robots_removed()) + " robots removed, on the pitch or seen in " +
            std::to_string(probe.removed_seen_frames()) + " frames after",
        probe.robots_removed() > 0 ? std::optional<double>(probe.removed_seen_frames())
                                   : std::nullopt,
        "frames");
  }
  if (e.battery_out_moves_below_m) {
    const double m = probe.battery_out_moved_m();
    add("battery_out_moves_below_m",
        probe.batteries_out() > 0 &&
                m<*e.battery_out_moves_below_m,
                  std::to_string(probe.batteries_out()) + " batteries out, farthest moved after " +
                      fmt(m) + " m (limit " + fmt(*e.battery_out_moves_below_m) + ")",
                  probe.batteries_out()> 0
            ? std::optional<double>(m)
            : std::nullopt,
        "m");
  }
  if (e.robots_stay_inside) {
    add(match::kInvariantCheck, probe.robots_inside(),
        probe.robots_inside() ? "all inside" : probe.outside_detail(), std::nullopt, "");
  }
  // The invariant must hold whatever the controller; of the other checks exactly those
  // expect_fail_with names for this controller must fail.
  const auto f = s.expect_fail_with.find(out.controller);
  const std::vector<std::string> none;
  const std::vector<std::string>& must_fail = f == s.expect_fail_with.end() ? none : f->second;
  out.expected_failure = !must_fail.empty();
  out.expectations_met = true;
  out.passed = true;
  for (const auto& c : out.checks) {
    const bool fail = std::find(must_fail.begin(), must_fail.end(), c.name) != must_fail.end();
    if (c.name != match::kInvariantCheck) out.expectations_met = out.expectations_met && c.passed;
    out.passed = out.passed && c.passed != fail;
  }
  return out;
}

ScenarioTally::ScenarioTally(const Scenario& s, match::ControllerKind controller)
    : s_(&s), controller_(controller) {
  const auto f = s.expect_fail_with.find(controller);
  for (const std::string& name : match::CheckNames(s.expect)) {
    CheckRate c;
    c.name = name;
    const auto m = s.min_rate.find(name);
    if (m != s.min_rate.end()) c.min_rate = m->second;
    c.must_fail = f != s.expect_fail_with.end() &&
                  std::find(f->second.begin(), f->second.end(), name) != f->second.end();
    checks_.push_back(c);
  }
}

void ScenarioTally::Add(std::uint64_t seed, const ScenarioOutcome& o) {
  if (o.checks.size() != checks_.size()) {
    throw std::logic_error("scenario " + s_->name + ": a seed gave " +
                           std::to_string(o.checks.size()) + " checks, not " +
                           std::to_string(checks_.size()));
  }
  for (std::size_t i = 0; i < checks_.size(); ++i) {
    CheckRate& c = checks_[i];
    const CheckOutcome& x = o.checks[i];
    if (x.name != c.name) throw std::logic_error("scenario check order: " + x.name);
    ++c.seeds;
    if (c.seeds == 1) c.first_measured = x.measured;
    if (x.value) c.values.push_back(*x.value);
    c.unit = x.unit;
    if (x.passed) {
      ++c.passes;
    } else {
      if (c.failed_seeds.empty()) c.failed_measured = x.measured;
      c.failed_seeds.push_back(seed);
    }
  }
  ++seeds_;
}

void ScenarioTally::AddViolations(std::uint64_t seed, long count,
                                  const std::vector<std::string>& first) {
  invariants_checked_ = true;
  violations_ += count;
  for (const std::string& v : first) {
    if (first_violations_.size() < 10) {
      first_violations_.push_back("seed " + std::to_string(seed) + ": " + v);
    }
  }
}

ScenarioRates ScenarioTally::Finish() const {
  ScenarioRates r;
  r.name = s_->name;
  r.controller = controller_;
  r.seeds = seeds_;
  r.checks = checks_;
  r.invariants_checked = invariants_checked_;
  r.invariant_violations = violations_;
  r.violations = first_violations_;
  r.passed = seeds_ > 0 && violations_ == 0;
  for (CheckRate& c : r.checks) {
    if (c.seeds > 0) c.wilson = Wilson(c.passes, c.seeds);
    // A bound that equals min to rounding counts as reaching it (1e-12: far below any
    // step of passes / seeds).
    c.met = c.seeds > 0 && (c.min_rate ? c.wilson.lo >= *c.min_rate - 1e-12 : c.passes == c.seeds);
    c.as_expected = c.met != c.must_fail;
    r.expected_failure = r.expected_failure || c.must_fail;
    r.passed = r.passed && c.as_expected;
  }
  return r;
}

std::string ValuesText(const CheckRate& c) {
  if (c.values.empty()) return "";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(c.unit == "s" || c.unit == "m" || c.unit.empty() ? 3 : 1);
  const std::string u = c.unit.empty() ? "" : " " + c.unit;
  o << "median " << Quantile(c.values, 0.5) << u << ", p95 " << Quantile(c.values, 0.95) << u
    << ", max " << *std::max_element(c.values.begin(), c.values.end()) << u;
  const int missing = c.seeds - static_cast<int>(c.values.size());
  if (missing > 0) o << " (none in " << missing << " seeds)";
  return o.str();
}

std::string RatesText(const ScenarioRates& r, const std::string& mode) {
  std::ostringstream out;
  const std::string ctl = ChoiceName(r.controller);
  out << (r.passed ? (r.expected_failure ? "XFAIL" : "PASS") : "FAIL") << "  " << r.name << " ["
      << ctl << ", " << mode << ", " << r.seeds << (r.seeds == 1 ? " seed" : " seeds") << "]";
  if (r.expected_failure) {
    out << "  (expected to fail with " << ctl << ":";
    for (const CheckRate& c : r.checks) {
      if (c.must_fail) out << " " << c.name;
    }
    out << ")";
  }
  out << "\n";
  for (const CheckRate& c : r.checks) {
    const char* tag =
        c.as_expected ? (c.must_fail ? "xfail" : "ok   ") : (c.must_fail ? "XPASS" : "FAIL ");
    out << "    " << tag << " " << c.name << ": ";
    if (c.seeds == 1) {
      out << c.first_measured;
    } else {
      std::ostringstream rate;
      rate.setf(std::ios::fixed);
      rate.precision(2);
      rate << c.passes << "/" << c.seeds << " seeds, rate " << c.wilson.estimate
           << ", Wilson 95 % [" << c.wilson.lo << ", " << c.wilson.hi << "]";
      if (c.min_rate) {
        rate << (c.wilson.lo >= *c.min_rate - 1e-12 ? " >= " : " < ") << "min " << *c.min_rate;
      } else {
        rate << ", every seed needed";
      }
      out << rate.str();
      const std::string v = ValuesText(c);
      if (!v.empty()) out << "; " << v;
      if (!c.failed_seeds.empty()) {
        out << "; first failing seed " << c.failed_seeds[0] << ": " << c.failed_measured;
      }
    }
    if (c.must_fail) out << (c.met ? " [expected to fail]" : "");
    out << "\n";
  }
  if (r.invariants_checked) {
    out << "    " << (r.invariant_violations == 0 ? "ok    " : "FAIL  ")
        << "invariants: " << r.invariant_violations << " violations\n";
    for (const std::string& v : r.violations) out << "           " << v << "\n";
  }
  return out.str();
}

}  // namespace sb::bench
