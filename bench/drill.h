#pragma once
// The shooting drill: one robot from a random posture against a random rolling
// ball, the same trials for every controller, success rates with Wilson
// intervals and the paired difference.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/stats.h"
#include "match/options.h"

namespace sb::bench {

using match::ControllerKind;
using match::MatchOptions;
using match::Mode;

/// One controller under test in a drill.
struct DrillEntry {
  std::string label;                             ///< name in the output ("fuzzy", "fuzzy-tuned")
  ControllerKind kind = ControllerKind::kFuzzy;  ///< which controller
  match::ControllerSettings settings;            ///< its gains and rule base
};

/// The paper's two controllers with the paper's gains.
std::vector<DrillEntry> PaperEntries();

/// The shooting drill: one robot from a random posture, a random rolling ball.
struct DrillOptions {
  Mode mode = Mode::kTruth;                          ///< observation source
  int trials = 50;                                   ///< trials per controller
  int jobs = 1;                                      ///< worker threads
  std::uint64_t seed = 1;                            ///< base seed
  double time_limit_s = 8.0;                         ///< a goal must come within this
  std::vector<DrillEntry> entries = PaperEntries();  ///< compared
  MatchOptions base;                                 ///< other options (latency, noise, ...)
};

/// One controller's drill outcome.
struct DrillResult {
  std::string label;          ///< the entry's label
  int trials = 0;             ///< trials run
  int goals = 0;              ///< trials that ended in a goal within the limit
  Interval rate;              ///< success rate with its Wilson interval
  MeanCi time_to_goal_s;      ///< over successful trials
  std::vector<bool> success;  ///< per trial
};

/// The options of drill trial `k` (placement drawn from the seed) for `entry`.
MatchOptions DrillTrialOptions(const DrillOptions& d, int k, const DrillEntry& entry);

/// Runs the drill for every controller on the same trials.
std::vector<DrillResult> RunDrill(const DrillOptions& d);

/// JSON of drill results (with the paired difference of the first two controllers).
nlohmann::ordered_json DrillJson(const std::vector<DrillResult>& r);

}  // namespace sb::bench
