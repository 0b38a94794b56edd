#include "bench/bench.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "bench/invariants.h"
#include "bench/parallel.h"
#include "bench/progress.h"
#include "common/rng.h"
#include "io/files.h"
#include "match/match.h"

namespace sb::bench {

std::uint64_t MatchSeed(std::uint64_t seed, std::int64_t index) {
  return Derive(seed, 0x6d61746368ull + static_cast<std::uint64_t>(index));
}

MatchOptions OptionsForMatch(const MatchOptions& base, std::int64_t index) {
  MatchOptions o = base;
  if (index % 2 == 1) {
    o.yellow_defends_left = !base.yellow_defends_left;
    o.initial.kicking_team = Opponent(base.initial.kicking_team);
  }
  return o;
}

std::vector<std::int64_t> ShardIndices(int matches, int shard, int count) {
  if (count < 1 || shard < 0 || shard >= count) throw std::invalid_argument("bad shard");
  std::vector<std::int64_t> out;
  for (std::int64_t i = 0; i < matches; ++i) {
    if ((i / 2) % count == shard) out.push_back(i);
  }
  return out;
}

io::json RunIdentity(const BenchOptions& b) {
  return io::RunJson(b.match, b.seed, b.matches, b.config_hash);
}

io::Record RunBenchMatch(const BenchOptions& b, std::int64_t index,
                         std::shared_ptr<match::VisionAssetsCache> assets) {
  const MatchOptions o = OptionsForMatch(b.match, index);
  io::Record rec;
  rec.run = RunIdentity(b);
  match::MatchConfig cfg = match::BuildMatchConfig(o);
  cfg.assets = std::move(assets);
  if (b.check_invariants) {
    InvariantChecker check(cfg.sim);
    rec.result = match::RunMatch(cfg, MatchSeed(b.seed, index), &check);
    if (check.count() > 0) {
      throw std::runtime_error("match " + std::to_string(index) + " (seed " +
                               std::to_string(MatchSeed(b.seed, index)) +
                               "): " + std::to_string(check.count()) +
                               " invariant violations, first: " + check.violations().front());
    }
  } else {
    rec.result = match::RunMatch(cfg, MatchSeed(b.seed, index));
  }
  rec.result.index = index;
  rec.result.swapped = index % 2 == 1;
  // As it reads back from a JSONL file (figures rounded to 1e-6), so a summary is
  // the same whether its records came from memory, a file, a resumed run or a merge.
  io::Record back = io::RecordFromJson(io::ToJson(rec));
  // The coasting count is in the file only for runs with faults (records without them stay
  // as they were); an exact integer, so keeping it changes no summary.
  back.result.coasting_frames = rec.result.coasting_frames;
  return back;
}

std::vector<match::MatchResult> RunBench(const BenchOptions& b,
                                         const std::vector<std::int64_t>& indices,
                                         const RecordSink& on_record) {
  if (b.matches < 1) throw std::invalid_argument("--matches must be >= 1");
  if (b.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  ProgressLine progress(static_cast<int>(indices.size()));
  // One camera configuration for the whole bench: its scene, calibration and
  // colour table are built by the first match and shared by the others.
  const auto assets = std::make_shared<match::VisionAssetsCache>();
  std::mutex sink_mutex;  // the sink is called serialised, in completion order
  auto run = [&](int k) {
    io::Record r = RunBenchMatch(b, indices[k], assets);
    std::ostringstream note;
    note << "last: " << r.result.home.goals << "-" << r.result.away.goals;
    progress.Tick(note.str());
    if (on_record) {
      std::lock_guard<std::mutex> lock(sink_mutex);
      on_record(r);
    }
    return std::move(r.result);
  };
  auto out = RunParallel<match::MatchResult>(static_cast<int>(indices.size()), b.jobs, run,
                                             [](int, const match::MatchResult&) {});
  progress.Finish();
  return out;
}

std::vector<match::MatchResult> RunBench(const BenchOptions& b, const RecordSink& on_record) {
  return RunBench(b, ShardIndices(b.matches, b.shard_index, b.shard_count), on_record);
}

std::vector<std::int64_t> CheckRecords(const std::vector<SourcedRecord>& records,
                                       const io::json* expected) {
  if (records.empty() && !expected) throw io::ConfigError("no match records");
  const io::json run = io::RunProper(expected ? *expected : records.front().record.run);
  const std::string run_where = expected ? "this run" : records.front().where;
  std::map<std::int64_t, std::string> seen;
  for (const SourcedRecord& s : records) {
    if (const auto d = io::FirstDifference(run, io::RunProper(s.record.run), "run")) {
      throw io::ConfigError(s.where + ": record of a different run than " + run_where + " (" + *d +
                            ")");
    }
    const std::int64_t i = s.record.result.index;
    if (i < 0) throw io::ConfigError(s.where + ": record has no match index");
    const auto [it, fresh] = seen.emplace(i, s.where);
    if (!fresh) {
      throw io::ConfigError(s.where + ": match index " + std::to_string(i) +
                            " appears twice (also at " + it->second + "; overlapping shards?)");
    }
  }
  const std::int64_t total = run.at("matches").get<std::int64_t>();
  std::vector<std::int64_t> missing;
  for (std::int64_t i = 0; i < total; ++i) {
    if (!seen.count(i)) missing.push_back(i);
  }
  if (!seen.empty() && seen.rbegin()->first >= total) {
    throw io::ConfigError(seen.rbegin()->second + ": match index " +
                          std::to_string(seen.rbegin()->first) + " beyond the run's " +
                          std::to_string(total) + " matches");
  }
  return missing;
}

void CheckBuilds(const std::vector<SourcedRecord>& records, const io::json* expected,
                 const std::string& expected_where) {
  const io::json* build = expected;
  std::string where = expected_where;
  for (const SourcedRecord& s : records) {
    if (!s.record.run.contains("build") || s.record.run.at("build").is_null()) {
      throw io::ConfigError(s.where +
                            ": record of an unknown build (no run.build: written before records "
                            "named their build); --allow-mixed-builds accepts it");
    }
    const io::json& mine = s.record.run.at("build");
    if (!build) {
      build = &mine;
      where = s.where;
    } else if (const auto d = io::FirstDifference(*build, mine, "run.build")) {
      throw io::ConfigError(s.where + ": record of a different build than " + where + " (" + *d +
                            "); --allow-mixed-builds accepts it");
    }
  }
}

std::vector<io::json> MixedBuilds(const std::vector<SourcedRecord>& records,
                                  const io::json* expected) {
  std::vector<io::json> builds;
  bool unknown = false;
  const auto add = [&](const io::json& b) {
    if (b.is_null()) unknown = true;
    if (std::find(builds.begin(), builds.end(), b) == builds.end()) builds.push_back(b);
  };
  if (expected) add(*expected);
  for (const SourcedRecord& s : records) {
    add(s.record.run.contains("build") ? s.record.run.at("build") : io::json(nullptr));
  }
  if (builds.size() < 2 && !unknown) builds.clear();
  return builds;
}

void AddSourcedRecords(const io::JsonlFile& f, const std::string& path,
                       std::vector<SourcedRecord>* out) {
  for (std::size_t k = 0; k < f.records.size(); ++k) {
    out->push_back({f.records[k], path + ":" + std::to_string(f.lines[k])});
  }
}

BenchFileRun RunBenchToFile(const BenchOptions& b, const std::string& path, bool resume,
                            const RecordSink& on_record) {
  namespace fs = std::filesystem;
  const io::json run = RunIdentity(b);
  const std::vector<std::int64_t> shard = ShardIndices(b.matches, b.shard_index, b.shard_count);
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  std::vector<SourcedRecord> old;
  std::uint64_t keep_bytes = 0;
  BenchFileRun res;
  if (exists && !resume && fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0) {
    throw io::ConfigError(path + ": exists; --resume continues it, or remove it first");
  }
  if (exists && resume) {
    const io::JsonlFile f = io::ReadJsonl(path, /*allow_partial_tail=*/true);
    AddSourcedRecords(f, path, &old);
    CheckRecords(old, &run);
    if (b.allow_mixed_builds) {
      res.builds = MixedBuilds(old, &run.at("build"));
    } else {
      CheckBuilds(old, &run.at("build"), "this build");
    }
    const std::set<std::int64_t> mine(shard.begin(), shard.end());
    for (const SourcedRecord& s : old) {
      if (!mine.count(s.record.result.index)) {
        throw io::ConfigError(s.where + ": match " + std::to_string(s.record.result.index) +
                              " is not in shard " + std::to_string(b.shard_index) + "/" +
                              std::to_string(b.shard_count));
      }
    }
    keep_bytes = f.good_bytes;
    if (f.partial_tail) fs::resize_file(path, keep_bytes);  // drop the killed writer's half line
  }
  std::set<std::int64_t> have;
  for (const SourcedRecord& s : old) have.insert(s.record.result.index);
  std::vector<std::int64_t> todo;
  for (std::int64_t i : shard) {
    if (!have.count(i)) todo.push_back(i);
  }
  std::FILE* out = std::fopen(path.c_str(), "ab");
  if (!out) throw io::ConfigError(path + ": cannot open for writing");
  res.reused = static_cast<int>(old.size());
  try {
    res.results = RunBench(b, todo, [&](const io::Record& r) {
      const std::string line = io::JsonlLine(r);
      if (std::fwrite(line.data(), 1, line.size(), out) != line.size() || std::fflush(out) != 0) {
        throw io::ConfigError(path + ": write failed");
      }
      ++res.played;
      if (on_record) on_record(r);
    });
  } catch (...) {
    std::fclose(out);
    throw;
  }
  if (std::fclose(out) != 0) throw io::ConfigError(path + ": write failed");
  // The file as it now stands: what was kept and what was written (each record is
  // already as it reads back, RunBenchMatch), without holding the file's JSON.
  for (SourcedRecord& s : old) res.results.push_back(std::move(s.record.result));
  std::sort(
      res.results.begin(), res.results.end(),
      [](const match::MatchResult& x, const match::MatchResult& y) { return x.index < y.index; });
  return res;
}

}  // namespace sb::bench
