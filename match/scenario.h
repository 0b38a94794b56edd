#pragma once
// Scenario files: a start placement, match options and expectations, read
// strictly from YAML (unknown keys and bad values name file:line:key), and
// the checks that turn a finished match into pass / fail.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "match/observer.h"
#include "match/options.h"
#include "match/result.h"
#include "match/yaml_util.h"

namespace sb::match {

/// A team must score (or shoot) within a time.
struct TeamWithin {
  TeamColor team = TeamColor::kYellow;  ///< the team
  double s = 0.0;                       ///< seconds from the start
};

/// A robot must reach a pose (within tolerances) within a time.
struct PoseWithin {
  RobotId robot;                  ///< which robot
  Pose2 pose;                     ///< target pose (theta in radians)
  double tol_m = 0.02;            ///< position tolerance
  double tol_rad = 0.0872664626;  ///< heading tolerance (default 5 degrees)
  bool check_heading = true;      ///< false: position only
  double s = 0.0;                 ///< seconds from the start
};

/// What a scenario expects; every set field is one check.
struct Expectations {
  std::optional<TeamWithin> goal_within;               ///< that team scores by then
  std::optional<TeamWithin> shot_within;               ///< that team shoots by then
  bool no_goal = false;                                ///< nobody scores
  std::optional<TeamColor> no_goal_against;            ///< that team concedes nothing
  std::optional<double> ball_error_mm_p95_below;       ///< vision ball error p95 (mm)
  std::optional<double> predictor_error_mm_p95_below;  ///< predictor error p95 (mm)
  std::optional<double> ball_found_rate_above;         ///< vision: share of frames with the ball
  std::optional<double> free_ball_within_s;            ///< a free ball is called by then
  std::optional<TeamWithin> touch_within;  ///< a robot of that team touches the ball by then
  std::vector<PoseWithin> reach;           ///< robot_reaches_pose_within_s
  bool robots_stay_inside = true;          ///< invariant: every robot stays on the pitch
};

/// A loaded scenario.
struct Scenario {
  std::string file;                          ///< source file
  std::string name;                          ///< name (defaults to the file stem)
  std::string description;                   ///< free text
  std::uint64_t seed = 1;                    ///< match seed
  TeamColor test_team = TeamColor::kYellow;  ///< the team --controller applies to
  MatchOptions options;                      ///< match options (truth mode by default in scenarios)
  Expectations expect;                       ///< checks
  std::vector<std::string> expect_fail_with;  ///< controllers expected to fail the checks
};

/// Reads the match-options keys of a scenario / config mapping into *o.
void ReadMatchOptions(StrictMap& m, MatchOptions* o);

/// Loads a scenario file; throws ConfigError "file:line: key: message".
Scenario LoadScenario(const std::string& path);

/// Parses scenario text (`name` stands for the file in messages).
Scenario ParseScenario(const std::string& text, const std::string& name);

/// Loads a match config file (the scenario schema without expectations).
MatchOptions LoadMatchOptionsFile(const std::string& path, std::uint64_t* seed = nullptr);

/// Sets the motion controller of the scenario's test team (and its goto robots).
void SetTestController(Scenario* s, const std::string& controller);

/// "yellow0" .. "blue2" -> RobotId; throws std::invalid_argument.
RobotId ParseRobotName(const std::string& s);
/// RobotId -> "yellow0" .. "blue2".
std::string RobotName(RobotId r);

/// Watches a match for the checks that need per-frame ground truth.
class ScenarioProbe : public MatchObserver {
 public:
  /// Probes the expectations of `s` on the given field half sizes.
  ScenarioProbe(const Expectations& e, double half_length_m, double half_width_m,
                double goal_depth_m);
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
  /// True when every robot stayed inside the pitch (goals included).
  bool robots_inside() const { return inside_; }
  /// A description of the first robot that left the pitch.
  const std::string& outside_detail() const { return outside_detail_; }

 private:
  Expectations e_;
  double half_length_, half_width_, goal_depth_;
  std::vector<std::optional<double>> reach_times_;
  std::optional<double> free_ball_s_;
  std::array<std::optional<double>, 2> touch_s_{};
  bool inside_ = true;
  std::string outside_detail_;
  std::optional<BallState> last_ball_;
};

/// One check's outcome.
struct CheckOutcome {
  std::string name;      ///< e.g. "goal_within_s"
  bool passed = false;   ///< met
  std::string measured;  ///< what was measured, human-readable
};

/// A scenario's outcome.
struct ScenarioOutcome {
  std::string name;                  ///< scenario name
  std::string controller;            ///< the test team's controller
  std::vector<CheckOutcome> checks;  ///< every check
  bool expectations_met = false;     ///< all checks passed
  bool expected_failure = false;     ///< the controller is in expect_fail_with
  bool passed = false;               ///< met (or, for an expected failure, not met)
};

/// Evaluates the checks on a finished match.
ScenarioOutcome Evaluate(const Scenario& s, const MatchResult& r, const ScenarioProbe& probe);

}  // namespace sb::match
