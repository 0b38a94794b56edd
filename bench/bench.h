#pragma once
// The goal-rate benchmark: many matches with seeds derived from one base seed,
// sides swapped on alternate matches, worker threads, shards that keep swapped
// pairs together, and JSONL files that survive an interrupted run (--resume).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/record.h"
#include "match/assets.h"
#include "match/options.h"

namespace sb::bench {

using match::MatchOptions;

/// A goal-rate benchmark run (or one shard of it).
struct BenchOptions {
  MatchOptions match;      ///< per-match options; yellow_controller = home, blue = away
  int matches = 10;        ///< matches in the whole benchmark (all shards)
  int jobs = 1;            ///< worker threads (each builds its own renderer)
  std::uint64_t seed = 1;  ///< base seed
  int shard_index = 0;     ///< this shard (0-based)
  int shard_count = 1;     ///< number of shards
  std::optional<std::uint64_t> config_hash;  ///< FNV-1a of the --config file, if any
  /// Check the invariants of bench/invariants.h every frame; a violation throws
  /// std::runtime_error naming the match (results are unaffected either way).
  bool check_invariants = false;
  /// RunBenchToFile with resume: keep records of other builds (listed in
  /// BenchFileRun::builds) instead of refusing them (--allow-mixed-builds).
  bool allow_mixed_builds = false;
};

/// The seed of match `index` of a benchmark with base seed `seed`.
std::uint64_t MatchSeed(std::uint64_t seed, std::int64_t index);

/// The options of match `index`: on odd matches home defends the right goal and
/// away kicks off the first half (the second half goes to the other team), so a
/// swapped pair (2k, 2k+1) cancels side and kickoff bias.
MatchOptions OptionsForMatch(const MatchOptions& base, std::int64_t index);

/// The match indices of a shard: whole swapped pairs, pair k = (2k, 2k+1) going to
/// shard k % count, so every shard is side-balanced on its own.
std::vector<std::int64_t> ShardIndices(int matches, int shard, int count);

/// The "run" object every record of this benchmark carries (shards share it).
io::json RunIdentity(const BenchOptions& b);

/// Plays match `index` of the benchmark; vision assets come from `assets` when
/// given (shared by the bench's matches), else are built for this match.
io::Record RunBenchMatch(const BenchOptions& b, std::int64_t index,
                         std::shared_ptr<match::VisionAssetsCache> assets = nullptr);

/// Called (serialised) with each record as its match ends, in completion order.
using RecordSink = std::function<void(const io::Record&)>;

/// Plays `indices` on b.jobs threads. Returns the match results in index order: the
/// whole records go to `on_record` only, so a long bench keeps a few hundred bytes a
/// match, not each record's copy of the run identity (RunIdentity(b) is the same for all).
std::vector<match::MatchResult> RunBench(const BenchOptions& b,
                                         const std::vector<std::int64_t>& indices,
                                         const RecordSink& on_record = {});

/// Plays the shard's matches (ShardIndices).
std::vector<match::MatchResult> RunBench(const BenchOptions& b, const RecordSink& on_record = {});

/// Where a record came from, for messages ("file:line").
struct SourcedRecord {
  io::Record record;  ///< the record
  std::string where;  ///< "file:line"
};

/// Appends the records of `f`, read from `path`, each with its "path:line".
void AddSourcedRecords(const io::JsonlFile& f, const std::string& path,
                       std::vector<SourcedRecord>* out);

/// Checks that records belong together: each has the run of `expected` (or of the
/// first record), and no index repeats. Throws io::ConfigError naming both places and
/// the first difference. Returns the indices of 0 .. run.matches - 1 that are absent.
/// Runs are compared without their "build" and "cpu" (io::RunProper): see CheckBuilds.
std::vector<std::int64_t> CheckRecords(const std::vector<SourcedRecord>& records,
                                       const io::json* expected = nullptr);

/// Checks that records are of one build: each has a run "build" (records written before
/// records named their build have none: an unknown build) equal to `expected` (or to the
/// first record's), which `expected_where` names. Throws io::ConfigError naming the
/// record, the reference and the first difference. The CPUs are not compared.
void CheckBuilds(const std::vector<SourcedRecord>& records, const io::json* expected = nullptr,
                 const std::string& expected_where = "");

/// The distinct builds of `expected` (if given) and the records, in order of first
/// appearance (null for an unknown build), when they are not all one known build;
/// empty when they are.
std::vector<io::json> MixedBuilds(const std::vector<SourcedRecord>& records,
                                  const io::json* expected = nullptr);

/// What RunBenchToFile did.
struct BenchFileRun {
  /// The result of every record of the shard in the file, index order (the kept ones
  /// as read, the played ones as written: the file is not read back).
  std::vector<match::MatchResult> results;
  int reused = 0;  ///< records that were already in the file (--resume)
  int played = 0;  ///< matches played now
  /// The distinct builds of the file's records, when allow_mixed_builds kept records
  /// of other builds (MixedBuilds); empty when all are this build's.
  std::vector<io::json> builds;
};

/// Runs the shard, appending each record to `path` (flushed) as its match ends, so an
/// interrupted run loses at most the matches in flight. Without `resume` the file must
/// not exist (or be empty). With it, the file's records must belong to this run and
/// shard, and to this build unless b.allow_mixed_builds; a partial last line (a killed writer) is
/// cut off, and only the missing indices are played. Throws io::ConfigError naming the file.
BenchFileRun RunBenchToFile(const BenchOptions& b, const std::string& path, bool resume,
                            const RecordSink& on_record = {});

}  // namespace sb::bench
