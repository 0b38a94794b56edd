#pragma once
// Match records as JSON: one object per match (`match --json`), one line per
// match in a bench's JSONL file. A record carries a "run" object with
// everything that defines the run it belongs to, so records of different runs
// cannot be merged or resumed together; every wall-clock figure sits under
// "timing", so the rest is bit-identical for the same seed.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "match/options.h"
#include "match/result.h"

namespace sb::io {

using json = nlohmann::ordered_json;

/// The most matches one run may have (bench --matches); a record naming more is refused.
inline constexpr std::int64_t kMaxMatches = 1'000'000;
/// The largest JSONL file read (records are ~2 kB: room for a whole run's records).
inline constexpr std::size_t kMaxJsonlBytes = std::size_t{4} << 30;

/// The program's version, as records carry it ("0.2.0").
const char* ProgramVersion();

/// The "run" object: what defines a run, then the "build" and "cpu" that make it
/// (io/build_info.h). `base` is the run's options before any per-match side swap;
/// `config_hash` the FNV-1a of the --config file, if any.
json RunJson(const match::MatchOptions& base, std::uint64_t base_seed, std::int64_t matches,
             std::optional<std::uint64_t> config_hash);

/// The run less its "build" and "cpu" (io/build_info.h): what records of one run share
/// whatever binary and machine wrote them. merge and --resume compare the builds apart,
/// and the CPUs not at all.
json RunProper(const json& run);

/// One record: the run it belongs to and the match's result.
struct Record {
  json run;                   ///< RunJson of its run
  match::MatchResult result;  ///< the match
};

/// The JSON object of a record (without "timing" when timing = false).
json ToJson(const Record& r, bool timing = true);

/// Reads a record back from ToJson's form; throws std::invalid_argument naming the field.
Record RecordFromJson(const json& j);

/// One JSONL line (with a trailing newline).
std::string JsonlLine(const Record& r);

/// The records of a JSONL file and where its last complete line ends.
struct JsonlFile {
  std::vector<Record> records;   ///< in file order
  std::vector<int> lines;        ///< line number of each record
  std::uint64_t good_bytes = 0;  ///< bytes up to the end of the last complete record
  bool partial_tail = false;     ///< the file ended in an incomplete line (a killed writer)
};

/// Reads a JSONL file; throws ConfigError "file:line: ..." on a bad line. With
/// allow_partial_tail, a last line without its newline that does not parse is
/// reported in partial_tail instead (what a killed bench leaves).
JsonlFile ReadJsonl(const std::string& path, bool allow_partial_tail = false);

/// As ReadJsonl, from the file's text; `path` names it in messages.
JsonlFile ParseJsonl(const std::string& text, const std::string& path,
                     bool allow_partial_tail = false);

/// The first place two JSON values differ, as "key.sub: a vs b"; nullopt when equal.
std::optional<std::string> FirstDifference(const json& a, const json& b,
                                           const std::string& prefix = "");

/// A short human summary of a match (a few lines).
std::string HumanSummary(const match::MatchResult& r);

}  // namespace sb::io
