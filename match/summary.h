#pragma once
// Goal-rate summaries over many matches, and the JSONL shard files they come
// from. A summary depends only on the set of records (sorted by index), so a
// sharded run merged gives exactly the summary of one run.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "match/result.h"
#include "match/stats.h"

namespace sb::match {

/// One controller's figures over a series (the bench's home or away side).
struct SideSummary {
  std::string controller;      ///< motion controller name
  MeanCi goals_per_match;      ///< mean goals per match with 95 % t-interval
  int goals = 0;               ///< total goals
  int shots = 0;               ///< total shots
  int shots_on_target = 0;     ///< total shots on target
  double shot_accuracy = 0.0;  ///< shots_on_target / shots (0 without shots)
  double conversion = 0.0;     ///< goals / shots (0 without shots)
  double possession = 0.0;     ///< mean possession share
};

/// The benchmark summary.
struct BenchSummary {
  int matches = 0;                    ///< records summarised
  SideSummary home;                   ///< the bench's --home controller
  SideSummary away;                   ///< the bench's --away controller
  MeanCi difference;                  ///< paired home - away goals per match
  WinDrawLoss home_wdl;               ///< home's wins, draws, losses
  std::vector<std::int64_t> missing;  ///< indices absent from 0..max (incomplete shards)
};

/// Summary of the records (any order; duplicates of an index are an error).
BenchSummary Summarize(std::vector<MatchResult> records);

/// JSON form of a summary (deterministic).
nlohmann::ordered_json ToJson(const BenchSummary& s);

/// A human table of the summary.
std::string HumanSummary(const BenchSummary& s);

/// One JSONL line (no timing fields when timing=false), with a trailing newline.
std::string JsonlLine(const MatchResult& r, bool timing = true);

/// Reads every record of a JSONL file; throws ConfigError naming file:line on a bad line.
std::vector<MatchResult> ReadJsonl(const std::string& path);

/// Parses "i/N" (0 <= i < N); throws std::invalid_argument otherwise.
std::pair<int, int> ParseShard(const std::string& s);

}  // namespace sb::match
