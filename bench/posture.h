#pragma once
// The posture drill: one robot from a random posture to a random target posture
// (position and heading), the same trials for every controller, on the dynamic
// sim (the real loop: motor lag, traction, slip, latency, measurement noise) or
// on the paper's kinematic model, eq. (1). Time to posture with order-statistic
// intervals, success within the time limit, final errors, paired difference.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/drill.h"
#include "bench/stats.h"
#include "match/options.h"

namespace sb::bench {

/// Where the drill's robot moves.
enum class Plant {
  kDynamic,    ///< the Box2D robot through the match loop (latency, noise, lag, slip)
  kKinematic,  ///< the ideal unicycle of eq. (1), commands held for T, no latency
};

/// A posture drill.
struct PostureOptions {
  Plant plant = Plant::kDynamic;    ///< where the robot moves
  int trials = 100;                 ///< trials per controller (the same for each)
  int jobs = 1;                     ///< worker threads
  std::uint64_t seed = 1;           ///< base seed: placements and measurement noise
  double time_limit_s = 8.0;        ///< a trial fails unless settled within this
  double pos_tol_m = 0.02;          ///< posture reached: within 2 cm ...
  double heading_tol_deg = 5.0;     ///< ... and 5 degrees
  double settle_s = 0.5;            ///< ... and staying there this long
  std::vector<DrillEntry> entries;  ///< the controllers compared (first two: paired)
  match::MatchOptions base;         ///< dynamic plant: mode, latency, noise, period
};

/// One trial's outcome.
struct PostureTrial {
  bool reached = false;              ///< settled within the limit
  double time_s = 0.0;               ///< start of the settled stretch (time_limit_s if not reached)
  double final_pos_err_mm = 0;       ///< at the end of the trial
  double final_heading_err_deg = 0;  ///< at the end of the trial
};

/// Start and target of trial `k` (any headings, at least 10 cm apart, on the pitch).
std::pair<Pose2, Pose2> PostureTrialPlacement(std::uint64_t seed, int k);

/// Runs one trial of `entry`.
PostureTrial RunPostureTrial(const PostureOptions& d, const DrillEntry& entry, int k);

/// Runs every entry on the same trials; result[e][k].
std::vector<std::vector<PostureTrial>> RunPostureDrill(const PostureOptions& d);

/// The drill's JSON: one object per entry label, plus "paired_difference_s" (first
/// minus second entry, per-trial times with failures counted at the limit).
nlohmann::ordered_json PostureJson(const PostureOptions& d,
                                   const std::vector<std::vector<PostureTrial>>& r);

}  // namespace sb::bench

/// Names of the drill plants ("dynamic", "kinematic").
template <>
struct sb::ChoiceTable<sb::bench::Plant> {
  static constexpr std::array<std::pair<bench::Plant, const char*>, 2> kNames{
      {{bench::Plant::kDynamic, "dynamic"}, {bench::Plant::kKinematic, "kinematic"}}};
};
