#pragma once
// A scenario as plain data: a start placement, match options and the
// expectations a finished match is checked against. Read by io/scenario_io.h,
// checked by bench/scenario_check.h.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/types.h"
#include "match/options.h"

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
  std::optional<TeamWithin> touch_within;        ///< a robot of that team touches the ball by then
  std::vector<PoseWithin> reach;                 ///< robot_reaches_pose_within_s
  std::optional<double> robot_contact_within_s;  ///< two robots touch (within 2 mm) by then
  std::optional<double> robot_overlap_mm_below;  ///< robot bodies never overlap this much
  /// Vision faults: after every injected drop burst or occlusion the ball is measured again
  /// within this many frames (0 = the first frame after it), and within this many frames of
  /// a light step or camera bump (0 = in the frame of the step); fails when none happened.
  /// Refused in truth mode, where the first frame after a gap always measures the ball.
  std::optional<int> reacquire_within_frames;
  /// Faults: each robot whose battery went out moves less than this from where it was
  /// then, to the end; fails when no battery went out.
  std::optional<double> battery_out_moves_below_m;
  /// Faults: the ball predictor coasted (ran without a measurement) more than this many
  /// frames over the match.
  std::optional<int> coasting_frames_above;
  /// Faults: the p95 of the predictor's ball error (estimate against the truth) over the
  /// frames it coasted is below this (mm); a blind spell's frames from a robot's touch on
  /// are left out (no predictor knows a kick it did not see). Fails when it never coasted.
  std::optional<double> coasting_error_mm_p95_below;
  /// Vision faults: in every frame the ball was under an injected occluder it was not
  /// measured and the predictor coasted; fails when the ball was never occluded. Refused in
  /// truth mode, where the occluder withholds the measurement by construction.
  bool coasts_while_occluded = false;
  /// Faults: each removed robot is off the pitch and unseen from the frame after its
  /// removal time; fails when no robot was removed.
  bool removed_robots_gone = false;
  bool robots_stay_inside = true;  ///< invariant: every robot on the pitch (sim::InsidePitch)
};

/// The check that is an invariant: it must hold in every seed whatever the controller, so
/// it takes no min_rate and cannot be named in expect_fail_with.
inline constexpr const char* kInvariantCheck = "robots_stay_inside";

/// The names of the checks `e` sets, in the order they are evaluated (one per reach
/// expectation: "robot_reaches_pose_within_s", or ".1", ".2", ... after it when several).
std::vector<std::string> CheckNames(const Expectations& e);

/// A loaded scenario.
struct Scenario {
  std::string file;                          ///< source file
  std::string name;                          ///< name (defaults to the file stem)
  std::string description;                   ///< free text
  std::uint64_t seed = 1;                    ///< base seed: the match seed of seed 0
  int seeds = 1;                             ///< matches run, one per derived seed
  TeamColor test_team = TeamColor::kYellow;  ///< the team --controller applies to
  MatchOptions options;                      ///< match options (truth mode by default in scenarios)
  Expectations expect;                       ///< checks
  /// Per check name: the least Wilson 95 % lower bound of passes / seeds it needs. A check
  /// not listed must pass in every seed.
  std::map<std::string, double> min_rate;
  /// Per controller of the test team: the checks that must fail with it (and only those).
  std::map<ControllerKind, std::vector<std::string>> expect_fail_with;
};

/// The sub-stream of common/rng.h's Derive() that scenario seeds k >= 1 come from.
inline constexpr std::uint64_t kScenarioSeedStream = 0x7363656e6172ull;  // "scenar"

/// The match seed of seed `k` (0 <= k < seeds) of a scenario with base seed `seed`: the
/// base seed itself for k = 0 (so `seeds: 1` plays the match of `seed:`), else
/// Derive(seed, kScenarioSeedStream + k) (common/rng.h).
std::uint64_t ScenarioSeed(std::uint64_t seed, int k);

/// Sets the motion controller of the scenario's test team (and its goto robots).
void SetTestController(Scenario* s, ControllerKind controller);

}  // namespace sb::match
