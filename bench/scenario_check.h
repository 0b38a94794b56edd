#pragma once
// Scenario checks: an observer that watches a match for the expectations that
// need per-frame ground truth, and the evaluation of a finished match.

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/field.h"
#include "match/metrics.h"
#include "match/observer.h"
#include "match/result.h"
#include "match/scenario.h"

namespace sb::bench {

using match::Expectations;
using match::FrameInfo;
using match::MatchResult;
using match::Scenario;

/// Watches a match for the checks that need per-frame ground truth.
class ScenarioProbe : public match::MatchObserver {
 public:
  /// Probes the expectations `e` on the pitch `field` with robots `robot`.
  ScenarioProbe(const Expectations& e, const FieldGeometry& field, const RobotParams& robot);
  /// Per frame.
  void OnFrame(const FrameInfo& info) override;
  /// Restarts (free balls are counted).
  void OnRestart(double time_s, bool kickoff) override;

  /// First time each reach expectation held (same order), if ever.
  const std::vector<std::optional<double>>& reach_times() const { return reach_times_; }
  /// Time of the first free ball, if any.
  std::optional<double> first_free_ball_s() const { return free_ball_s_; }
  /// First touch time per team (yellow, blue).
  const std::array<std::optional<double>, 2>& first_touch_s() const { return touch_s_; }
  /// True when every robot stayed inside the pitch (sim::InsidePitch, goals included).
  bool robots_inside() const { return inside_; }
  /// A description of the first robot that left the pitch.
  const std::string& outside_detail() const { return outside_detail_; }
  /// First time two active robots came within 2 mm of each other, if ever.
  std::optional<double> first_contact_s() const { return contact_s_; }
  /// Deepest overlap of two robot bodies over the match (m; <= 0: never overlapped).
  double max_overlap_m() const { return max_overlap_m_; }
  /// Injected drop bursts seen (runs of burst-dropped frames).
  int bursts() const { return bursts_; }
  /// The most frames any burst's end waited for the ball to be measured again (a wait
  /// still open at the end counts as far as it got).
  int worst_reacquire_frames() const {
    return waiting_ ? std::max(worst_reacquire_, *waiting_) : worst_reacquire_;
  }
  /// Blind spells seen: runs of frames burst-dropped or with the ball occluded.
  int gaps() const { return gaps_; }
  /// Light steps and camera bumps seen.
  int camera_steps() const { return camera_steps_; }
  /// Frames the ball predictor coasted.
  int coasting_frames() const { return coasting_; }
  /// Frames the ball was under an injected occluder.
  int occluded_frames() const { return occluded_; }
  /// Of those, frames the ball was measured anyway / the predictor did not coast.
  int occluded_measured() const { return occluded_measured_; }
  /// Of occluded frames, those the predictor did not coast.
  int occluded_not_coasting() const { return occluded_not_coasting_; }
  /// Wheel commands issued beyond the top wheel speed (or not finite).
  int commands_over_limit() const { return over_limit_; }
  /// The largest wheel command issued (|m/s|).
  double max_command_mps() const { return max_cmd_; }
  /// Robots removed (faults), and frames one was on the pitch or seen after removal.
  int robots_removed() const { return removed_; }
  /// Frames a removed robot was still active or measured after its removal frame.
  int removed_seen_frames() const { return removed_seen_; }
  /// Robot-frames of wheel slip.
  int slip_frames() const { return slip_frames_; }
  /// Frames with a latency spike.
  int latency_spike_frames() const { return spike_frames_; }
  /// Robots whose battery went out.
  int batteries_out() const { return batteries_out_; }
  /// The farthest any of them got from where it was when its battery went out (m).
  double battery_out_moved_m() const { return battery_moved_m_; }

 private:
  Expectations e_;
  FieldGeometry field_;
  RobotParams robot_;
  match::TouchDetector touch_;
  std::vector<std::optional<double>> reach_times_;
  std::optional<double> free_ball_s_;
  std::array<std::optional<double>, 2> touch_s_{};
  bool inside_ = true;
  std::string outside_detail_;
  std::optional<double> contact_s_;
  double max_overlap_m_ = -1e9;
  bool in_burst_ = false;
  int bursts_ = 0;
  std::optional<int> waiting_;  // frames since the last burst ended without the ball
  int worst_reacquire_ = 0;
  bool in_gap_ = false;
  int gaps_ = 0, camera_steps_ = 0, coasting_ = 0, occluded_ = 0, occluded_measured_ = 0,
      occluded_not_coasting_ = 0, over_limit_ = 0, removed_ = 0, removed_seen_ = 0,
      slip_frames_ = 0, spike_frames_ = 0;
  double max_cmd_ = 0.0;
  std::array<bool, kNumRobots> removed_at_{};
  std::array<std::optional<Vec2>, kNumRobots> battery_at_{};
  int batteries_out_ = 0;
  double battery_moved_m_ = 0.0;
};

/// One check's outcome.
struct CheckOutcome {
  std::string name;      ///< e.g. "goal_within_s"
  bool passed = false;   ///< met
  std::string measured;  ///< what was measured, human-readable
};

/// A scenario's outcome.
struct ScenarioOutcome {
  std::string name;                                                  ///< scenario name
  match::ControllerKind controller = match::ControllerKind::kFuzzy;  ///< the test team's controller
  std::vector<CheckOutcome> checks;                                  ///< every check
  bool expectations_met = false;                                     ///< all checks passed
  bool expected_failure = false;  ///< the controller is in expect_fail_with
  bool passed = false;            ///< met (or, for an expected failure, not met)
};

/// Evaluates the checks on a finished match.
ScenarioOutcome Evaluate(const Scenario& s, const MatchResult& r, const ScenarioProbe& probe);

/// The checks as a JSON array of {"check", "passed", "measured"} (json or ordered_json).
template <typename Json>
Json ChecksJson(const ScenarioOutcome& o) {
  Json checks = Json::array();
  for (const auto& ch : o.checks) {
    checks.push_back({{"check", ch.name}, {"passed", ch.passed}, {"measured", ch.measured}});
  }
  return checks;
}

/// The checks as text: one indented "ok   name: measured" or "FAIL ..." line each.
std::string ChecksText(const ScenarioOutcome& o);

}  // namespace sb::bench
