#pragma once
// Many matches: the goal-rate benchmark (seeds derived from one base seed,
// sides swapped on alternate matches, worker threads, shards), the shooting
// drill and parameter sweeps.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "match/options.h"
#include "match/result.h"
#include "match/stats.h"
#include "match/summary.h"

namespace sb::match {

/// A goal-rate benchmark run (or one shard of it).
struct BenchOptions {
  MatchOptions match;      ///< per-match options; yellow_controller = home, blue = away
  int matches = 10;        ///< matches in the whole benchmark (all shards)
  int jobs = 1;            ///< worker threads (each builds its own renderer)
  std::uint64_t seed = 1;  ///< base seed
  int shard_index = 0;     ///< this shard (0-based)
  int shard_count = 1;     ///< number of shards
};

/// The seed of match `index` of a benchmark with base seed `seed`.
std::uint64_t MatchSeed(std::uint64_t seed, std::int64_t index);

/// The options of match `index`: on odd matches home defends the right goal and
/// away kicks off (cancels side and kickoff bias).
MatchOptions OptionsForMatch(const MatchOptions& base, std::int64_t index);

/// The match indices of a shard: index % count == shard.
std::vector<std::int64_t> ShardIndices(int matches, int shard, int count);

/// Runs the shard's matches on `jobs` threads. `on_result` is called (serialised)
/// in index order as results become available. Returns the results in index order.
std::vector<MatchResult> RunBench(const BenchOptions& b,
                                  const std::function<void(const MatchResult&)>& on_result = {});

/// The shooting drill: one robot from a random posture, a random rolling ball.
struct DrillOptions {
  Mode mode = Mode::kTruth;   ///< observation source
  int trials = 50;            ///< trials per controller
  int jobs = 1;               ///< worker threads
  std::uint64_t seed = 1;     ///< base seed
  double time_limit_s = 8.0;  ///< a goal must come within this
  std::vector<std::string> controllers = {"fuzzy", "proportional"};  ///< compared
  MatchOptions base;  ///< other options (latency, noise, ...)
};

/// One controller's drill outcome.
struct DrillResult {
  std::string controller;     ///< motion controller
  int trials = 0;             ///< trials run
  int goals = 0;              ///< trials that ended in a goal within the limit
  Interval rate;              ///< success rate with its Wilson interval
  MeanCi time_to_goal_s;      ///< over successful trials
  std::vector<bool> success;  ///< per trial
};

/// The options of drill trial `k` (placement drawn from the seed) for `controller`.
MatchOptions DrillTrialOptions(const DrillOptions& d, int k, const std::string& controller);

/// Runs the drill for every controller on the same trials.
std::vector<DrillResult> RunDrill(const DrillOptions& d);

/// JSON of drill results (with the paired difference of the first two controllers).
nlohmann::ordered_json DrillJson(const std::vector<DrillResult>& r);

/// A parameter sweep: the benchmark at each value of camera noise or latency.
struct SweepOptions {
  BenchOptions bench;          ///< the benchmark at each point
  std::string parameter;       ///< "noise" or "latency"
  std::vector<double> values;  ///< noise: camera sigma (vision) or mm (truth); latency: ms
};

/// One point of a sweep.
struct SweepPoint {
  double value = 0.0;    ///< parameter value
  BenchSummary summary;  ///< benchmark summary there
};

/// Parses "noise=0,1,2,4" / "latency=35,70"; throws std::invalid_argument.
SweepOptions ParseSweep(const std::string& spec, const BenchOptions& bench);

/// Runs the sweep.
std::vector<SweepPoint> RunSweep(const SweepOptions& s);

/// A plot of goals per match (with 95 % CIs) against the parameter.
cv::Mat DrawSweepPlot(const SweepOptions& s, const std::vector<SweepPoint>& points);

/// JSON of a sweep.
nlohmann::ordered_json SweepJson(const SweepOptions& s, const std::vector<SweepPoint>& points);

}  // namespace sb::match
