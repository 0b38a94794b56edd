#pragma once
// Goal-rate summaries over many matches. A summary depends only on the set of
// records (sorted by index), so a sharded or resumed run gives exactly the
// summary of one uninterrupted run.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/stats.h"
#include "match/result.h"

namespace sb::bench {

using match::ControllerKind;
using match::MatchResult;

/// One controller's figures over a series (the bench's home or away side).
struct SideSummary {
  ControllerKind controller = ControllerKind::kFuzzy;  ///< motion controller
  bool external = false;                               ///< a team played over the network (serve)
  MeanCi goals_per_match;      ///< mean goals per match, 95 % CountRate interval (never < 0)
  int goals = 0;               ///< total goals
  int shots = 0;               ///< total shots
  int shots_on_target = 0;     ///< total shots on target
  double shot_accuracy = 0.0;  ///< shots_on_target / shots (0 without shots)
  double conversion = 0.0;     ///< goals / shots (0 without shots)
  double possession = 0.0;     ///< mean possession share
  int halves_kicked_off = 0;   ///< halves this side kicked off (balanced over swapped pairs)
};

/// The benchmark summary.
struct BenchSummary {
  int matches = 0;                         ///< records summarised
  double duration_s = 0.0;                 ///< seconds per match
  match::Mode mode = match::Mode::kTruth;  ///< observation source of the matches
  SideSummary home;                        ///< the bench's --home controller
  SideSummary away;                        ///< the bench's --away controller
  MeanCi difference;                       ///< paired home - away goals per match (t-interval)
  WinDrawLoss home_wdl;                    ///< home's wins, draws, losses
  std::vector<std::int64_t> missing;       ///< indices of the run absent (set by the caller)
  bool partial = false;                    ///< merge --partial: a summary of part of the run
  int warned = 0;  ///< matches with a plausibility warning (their records' "warnings")
  /// The distinct builds of the records (null: unknown) when they are not all one
  /// build (--allow-mixed-builds, bench::MixedBuilds); empty when they are.
  std::vector<nlohmann::ordered_json> builds;
};

/// Summary of the records (any order; duplicates of an index are an error).
BenchSummary Summarize(std::vector<MatchResult> records);

/// JSON form of a summary (deterministic).
nlohmann::ordered_json ToJson(const BenchSummary& s);

/// The JSON form of an interval: {"n", "mean", "sd", "ci95": [lo, hi], "ci_method"}, with
/// "ci95": null and "ci_note": "n too small" when !m.shown.
nlohmann::ordered_json IntervalJson(const MeanCi& m, const char* method);

/// Puts m's interval in `j`: "ci95": [lo, hi] (rounded to 1e-6 when `round`) or, below
/// kMinIntervalN, null plus "ci_note": kSmallNNote. A "ci95" key already in `j` keeps
/// its place. One form for the bench, ablate and sweep reports.
void SetCi95(const MeanCi& m, nlohmann::ordered_json* j, bool round = false);

/// "3.80 [3.43, 4.20]" (each number printed with printf's `num`), or "3.80 (n too small)".
std::string IntervalText(const MeanCi& m, const char* num = "%.2f");

/// Lines saying that records of several builds were summarised, each build in full
/// (its JSON); "" for no builds.
std::string MixedBuildsText(const std::vector<nlohmann::ordered_json>& builds);

/// A human table of the summary, every figure with its unit.
std::string HumanSummary(const BenchSummary& s);

/// Parses "i/N" (0 <= i < N); throws std::invalid_argument otherwise.
std::pair<int, int> ParseShard(const std::string& s);

}  // namespace sb::bench
