#pragma once
// Per-match results as plain data (their JSON form is io/record.h).
// Everything except `timing` is a pure function of the configuration and the seed.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/types.h"
#include "controller/fuzzy.h"
#include "match/options.h"

namespace sb::match {

/// Error statistics of a set of samples (millimetres or degrees).
struct ErrorStats {
  int n = 0;          ///< samples
  double rmse = 0.0;  ///< root mean square
  double p95 = 0.0;   ///< 95th percentile
  double max = 0.0;   ///< largest sample
};

/// ErrorStats of the samples (all zero when empty).
ErrorStats Summarize(const std::vector<double>& samples);

/// One team's figures in a match.
struct TeamResult {
  ControllerKind controller = ControllerKind::kFuzzy;  ///< motion controller
  TeamColor color = TeamColor::kYellow;                ///< team colour
  int attack_sign = +1;                                ///< +1 attacks the +x goal at kickoff
  int goals = 0;                                       ///< goals scored
  int shots = 0;            ///< touches sending the ball towards the opponent's goal line
  int shots_on_target = 0;  ///< of which rolling straight into the goal mouth
  std::optional<double> time_to_first_shot_s;  ///< simulated time of the first shot
  double possession = 0.0;                     ///< share of frames this team was nearest the ball
  bool external = false;  ///< driven over the network (serve); `controller` then unused
};

/// Vision figures (vision mode; in truth mode only the counters are set).
struct VisionMetrics {
  ErrorStats ball_mm;            ///< detected vs true ball centre
  ErrorStats robot_mm;           ///< detected vs true robot centres
  ErrorStats heading_deg;        ///< detected vs true headings
  double ball_found_rate = 0.0;  ///< frames with a ball detection / frames processed
  double window_hit_rate = 0.0;  ///< frames found in the dynamic window / frames processed
  int frames_dropped = 0;        ///< frames the camera dropped
  /// Active robots detected / active robots in the frames processed (not in the
  /// record, which stays byte for byte; its warnings quote it).
  double robot_found_rate = 0.0;
};

/// Below these found rates a vision run is implausible: its errors and goals
/// measure a camera the colour table or calibration does not cover, not play.
inline constexpr double kMinBallFoundRate = 0.90;
inline constexpr double kMinRobotFoundRate = 0.95;

/// A goal, for logs and plots.
struct GoalEvent {
  double time_s = 0.0;                    ///< when the referee counted it
  TeamColor scorer = TeamColor::kYellow;  ///< the team credited
  Vec2 ball;                              ///< ball position just before the placement
};

/// Wall-clock figures: the only part of a result that is not deterministic.
struct Timing {
  double wall_s = 0.0;           ///< wall time of the match
  double realtime_factor = 0.0;  ///< duration / wall time
  double vision_ms_mean = 0.0;   ///< mean vision time per processed frame
  double windowed_rate = 0.0;    ///< processed frames rendered windowed (the rest whole)
};

/// Everything one match reports.
struct MatchResult {
  std::int64_t index = -1;               ///< match number inside a benchmark (-1: single match)
  std::uint64_t seed = 0;                ///< the match seed
  double duration_s = 0.0;               ///< simulated length
  Mode mode = Mode::kVision;             ///< observation source
  bool swapped = false;                  ///< home defended the right goal / away kicked off
  TeamResult home;                       ///< home team (yellow)
  TeamResult away;                       ///< away team (blue)
  std::vector<TeamColor> half_kickoffs;  ///< who kicked off each half, in order
  int frames = 0;                        ///< control frames run
  int kickoffs = 0;                      ///< kickoff placements after goals
  int free_balls = 0;                    ///< free-ball placements
  VisionMetrics vision;                  ///< vision errors
  ErrorStats predictor_mm;               ///< predicted ball (at now + latency) vs truth then
  int coasting_frames = 0;               ///< frames the ball predictor coasted (no measurement)
  std::vector<GoalEvent> goals;          ///< every goal
  std::uint64_t final_hash = 0;          ///< Hash() of the final world state
  /// Per team colour (yellow, blue): each fuzzy rule's activation share over the match
  /// (only when MatchConfig::collect_rule_stats; empty for a proportional team).
  std::array<std::vector<controller::RuleShare>, 2> rule_stats;
  /// Plausibility warnings (vision mode: found rates below kMin*FoundRate), one line
  /// each; empty for a plausible run.
  std::vector<std::string> warnings;
  Timing timing;  ///< wall-clock figures (not deterministic)
};

/// The plausibility warnings of a result (empty in truth mode, where the rates
/// are the injected noise's).
std::vector<std::string> PlausibilityWarnings(const MatchResult& r);

}  // namespace sb::match
