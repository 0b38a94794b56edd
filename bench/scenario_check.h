#pragma once
// Scenario checks: an observer that watches a match for the expectations that
// need per-frame ground truth, and the evaluation of a finished match.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/stats.h"
#include "common/field.h"
#include "common/stats.h"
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

  /// First time each reach expectation held (same order), if ever (also after its limit).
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
  /// The ball estimate's error against the truth in each frame the predictor coasted, up
  /// to a robot's touch in that blind spell (mm).
  const std::vector<double>& coasting_errors_mm() const { return coasting_err_mm_; }
  /// Robots removed (faults), and frames one was on the pitch or seen after removal.
  int robots_removed() const { return removed_; }
  /// Frames a removed robot was still active or measured after its removal frame.
  int removed_seen_frames() const { return removed_seen_; }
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
      occluded_not_coasting_ = 0, removed_ = 0, removed_seen_ = 0;
  std::vector<double> coasting_err_mm_;
  bool touched_blind_ = false;  // a robot touched the ball since the predictor began coasting
  std::array<bool, kNumRobots> removed_at_{};
  std::array<std::optional<Vec2>, kNumRobots> battery_at_{};
  int batteries_out_ = 0;
  double battery_moved_m_ = 0.0;
};

/// One check's outcome in one match.
struct CheckOutcome {
  std::string name;             ///< e.g. "goal_within_s"
  bool passed = false;          ///< met
  std::string measured;         ///< what was measured, human-readable
  std::optional<double> value;  ///< the figure compared with the limit, when there was one
  std::string unit;             ///< of `value` ("s", "mm", "frames", ...)
};

/// A scenario's outcome in one match (one seed).
struct ScenarioOutcome {
  std::string name;                                                  ///< scenario name
  match::ControllerKind controller = match::ControllerKind::kFuzzy;  ///< the test team's controller
  std::vector<CheckOutcome> checks;                                  ///< every check
  bool expectations_met = false;  ///< every check but the invariant passed
  bool expected_failure = false;  ///< expect_fail_with names checks for this controller
  /// The invariant held, the checks expect_fail_with names for this controller failed and
  /// every other check passed.
  bool passed = false;
};

/// Evaluates the checks on a finished match (one seed; min_rate applies over seeds only).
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

/// One check counted over a scenario's seeds.
struct CheckRate {
  std::string name;                ///< e.g. "goal_within_s"
  int passes = 0;                  ///< seeds in which it held
  int seeds = 0;                   ///< seeds run
  Interval wilson;                 ///< passes / seeds with its 95 % Wilson interval
  std::optional<double> min_rate;  ///< the file's min_rate (none: every seed must pass)
  /// The pass rule: with a min_rate, the Wilson 95 % lower bound of passes / seeds is at
  /// least min_rate; without one, it held in every seed.
  bool met = false;
  bool must_fail = false;                   ///< expect_fail_with names it for this controller
  bool as_expected = false;                 ///< met, or not met when it must fail
  std::vector<std::uint64_t> failed_seeds;  ///< match seeds in which it did not hold
  std::vector<double> values;               ///< the figure of each seed that had one
  std::string unit;                         ///< of `values`
  std::string first_measured;               ///< seed 0's measurement, human-readable
  std::string failed_measured;              ///< the first failing seed's, if any
};

/// A scenario's outcome over its seeds.
struct ScenarioRates {
  std::string name;                                                  ///< scenario name
  match::ControllerKind controller = match::ControllerKind::kFuzzy;  ///< the test team's controller
  int seeds = 0;                                                     ///< seeds run
  std::vector<CheckRate> checks;        ///< every check, in the scenario's order
  bool expected_failure = false;        ///< expect_fail_with names checks for this controller
  bool invariants_checked = false;      ///< --check-invariants ran
  long invariant_violations = 0;        ///< violations over every seed
  std::vector<std::string> violations;  ///< the first few, "seed N: t=...: what"
  bool passed = false;                  ///< every check as expected and no invariant violated
};

/// Counts per-seed outcomes of one scenario and one controller.
class ScenarioTally {
 public:
  /// For scenario `s` played with `controller` (the test team's).
  ScenarioTally(const Scenario& s, match::ControllerKind controller);
  /// One seed's outcome (checks in the order of match::CheckNames).
  void Add(std::uint64_t seed, const ScenarioOutcome& o);
  /// One seed's --check-invariants result: `count` violations, the first ones `first`.
  void AddViolations(std::uint64_t seed, long count, const std::vector<std::string>& first);
  /// The rates and the verdict over the seeds added so far.
  ScenarioRates Finish() const;

 private:
  const Scenario* s_;
  match::ControllerKind controller_;
  std::vector<CheckRate> checks_;
  int seeds_ = 0;
  bool invariants_checked_ = false;
  long violations_ = 0;
  std::vector<std::string> first_violations_;
};

/// Median, p95 and max of a check's figures over the seeds, e.g. "median 3.1 s, p95 3.9 s,
/// max 4.0 s (none in 2 seeds)"; "" when no seed had one.
std::string ValuesText(const CheckRate& c);

/// The rates as text: a verdict line, then one indented line per check.
std::string RatesText(const ScenarioRates& r, const std::string& mode);

/// The rates as JSON: "seeds", "passed", "expected_failure", per check "check", "passed"
/// (as expected), "met", "must_fail", "successes", "seeds", "rate", "wilson95" [lo, hi],
/// "min_rate" (null: every seed), "failed_seeds", "values" {median, p95, max, missing},
/// "measured" (seed 0's); and "invariants" when checked.
template <typename Json>
Json RatesJson(const ScenarioRates& r) {
  Json checks = Json::array();
  for (const CheckRate& c : r.checks) {
    Json values = nullptr;
    if (!c.values.empty()) {
      values = {{"median", Quantile(c.values, 0.5)},
                {"p95", Quantile(c.values, 0.95)},
                {"max", *std::max_element(c.values.begin(), c.values.end())},
                {"unit", c.unit},
                {"missing", c.seeds - static_cast<int>(c.values.size())}};
    }
    Json min = nullptr;
    if (c.min_rate) min = *c.min_rate;
    checks.push_back({{"check", c.name},
                      {"passed", c.as_expected},
                      {"met", c.met},
                      {"must_fail", c.must_fail},
                      {"successes", c.passes},
                      {"seeds", c.seeds},
                      {"rate", c.wilson.estimate},
                      {"wilson95", {c.wilson.lo, c.wilson.hi}},
                      {"min_rate", min},
                      {"failed_seeds", c.failed_seeds},
                      {"values", values},
                      {"measured", c.first_measured}});
  }
  Json out = {{"seeds", r.seeds},
              {"passed", r.passed},
              {"expected_failure", r.expected_failure},
              {"checks", checks}};
  if (r.invariants_checked) {
    out["invariants"] = {{"violations", r.invariant_violations}, {"first", r.violations}};
  }
  return out;
}

}  // namespace sb::bench
