#include "bench/bench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "bench/summary.h"
#include "io/files.h"
#include "match/match.h"

namespace sb::bench {
namespace {

using match::ControllerKind;

BenchOptions Short(int matches, double duration_s = 2.0) {
  BenchOptions b;
  b.match.mode = match::Mode::kTruth;
  b.match.duration_s = duration_s;
  b.matches = matches;
  b.seed = 11;
  return b;
}

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(BenchTest, ShardsKeepSwappedPairsTogetherAndCoverEveryMatchOnce) {
  for (int count : {1, 2, 3, 4}) {
    std::set<std::int64_t> all;
    for (int s = 0; s < count; ++s) {
      const auto idx = ShardIndices(11, s, count);
      for (std::int64_t i : idx) {
        EXPECT_TRUE(all.insert(i).second) << i;
        // The partner of every match is in the same shard (when the run has it).
        const std::int64_t partner = i ^ 1;
        if (partner < 11) {
          EXPECT_NE(std::find(idx.begin(), idx.end(), partner), idx.end()) << i;
        }
      }
    }
    EXPECT_EQ(all.size(), 11u) << count;
  }
  EXPECT_EQ(ShardIndices(8, 1, 2), (std::vector<std::int64_t>{2, 3, 6, 7}));
}

// Over each swapped pair every controller kicks off two of the four halves
// (before the fix the second half always went to blue: 3 of 4 for one side).
TEST(BenchTest, EveryPairOfMatchesIsKickoffBalanced) {
  const auto results = RunBench(Short(4));
  ASSERT_EQ(results.size(), 4u);
  for (int pair = 0; pair < 2; ++pair) {
    std::map<ControllerKind, int> halves;
    for (int k = 0; k < 2; ++k) {
      const match::MatchResult& r = results[2 * pair + k];
      ASSERT_EQ(r.half_kickoffs.size(), 2u);
      EXPECT_NE(r.half_kickoffs[0], r.half_kickoffs[1]) << "index " << r.index;
      for (TeamColor t : r.half_kickoffs) {
        ++halves[t == r.home.color ? r.home.controller : r.away.controller];
      }
    }
    EXPECT_EQ(halves[ControllerKind::kFuzzy], 2) << "pair " << pair;
    EXPECT_EQ(halves[ControllerKind::kProportional], 2) << "pair " << pair;
  }
  const BenchSummary s = Summarize(results);
  EXPECT_EQ(s.home.halves_kicked_off, s.away.halves_kicked_off);
}

// Match `index` of `b` played on its own with RunMatch, not through the bench: its seed,
// and on odd matches home defends the right goal and away kicks off (bench.h).
match::MatchResult Alone(const BenchOptions& b, std::int64_t index) {
  MatchOptions o = b.match;
  const bool swapped = index % 2 == 1;
  if (swapped) {
    o.yellow_defends_left = !o.yellow_defends_left;
    o.initial.kicking_team = Opponent(o.initial.kicking_team);
  }
  match::MatchResult r = match::RunMatch(match::BuildMatchConfig(o), MatchSeed(b.seed, index));
  r.index = index;
  r.swapped = swapped;
  return r;
}

TEST(BenchTest, RecordsMinusTimingAreIdenticalForOneAndTwoJobs) {
  BenchOptions one = Short(4, 3.0), two = one;
  two.jobs = 2;
  // Whole records, as the sink gets them (the returned results lack the run).
  std::vector<io::Record> a, b;
  const auto ra = RunBench(one, [&](const io::Record& r) { a.push_back(r); });
  const auto rb = RunBench(two, [&](const io::Record& r) { b.push_back(r); });
  auto by_index = [](const io::Record& x, const io::Record& y) {
    return x.result.index < y.result.index;
  };
  std::sort(a.begin(), a.end(), by_index);
  std::sort(b.begin(), b.end(), by_index);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(io::ToJson(a[i], false).dump(), io::ToJson(b[i], false).dump()) << i;
    EXPECT_EQ(a[i].run, RunIdentity(one)) << i;
    // The record and the returned result (one job and two) are the match played alone.
    const io::json alone =
        io::ToJson(io::Record{RunIdentity(one), Alone(one, static_cast<std::int64_t>(i))}, false);
    for (const io::Record& r : {a[i], io::Record{a[i].run, ra[i]}, io::Record{b[i].run, rb[i]}}) {
      const auto d = io::FirstDifference(alone, io::ToJson(r, false));
      EXPECT_FALSE(d) << "match " << i << ", alone vs bench: " << *d;
    }
  }
  // And different matches do differ in more than their seed.
  io::json x = io::ToJson(a[0], false), y = io::ToJson(a[2], false);
  x.erase("seed"), y.erase("seed"), x.erase("index"), y.erase("index");
  EXPECT_NE(x.dump(), y.dump());
}

TEST(BenchTest, CheckRecordsRefusesOtherRunsAndDuplicatesAndListsMissingIndices) {
  BenchOptions b = Short(6);
  const io::json run = RunIdentity(b);
  auto rec = [&](std::int64_t i, const io::json& r) {
    io::Record x;
    x.run = r;
    x.result.index = i;
    return SourcedRecord{x, "f.jsonl:" + std::to_string(i + 1)};
  };
  // Missing indices include those after the highest present: the run knows its total.
  EXPECT_EQ(CheckRecords({rec(0, run), rec(1, run), rec(3, run)}),
            (std::vector<std::int64_t>{2, 4, 5}));
  try {
    CheckRecords({rec(0, run), rec(0, run)});
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
  }
  BenchOptions other = b;
  other.match.latency_ms = 70;
  try {
    CheckRecords({rec(0, run), rec(1, RunIdentity(other))});
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("f.jsonl:2: record of a different run"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("run.latency_ms: 35 vs 70"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(CheckRecords({rec(6, run)}), io::ConfigError);  // beyond the run's matches
}

// Builds are compared apart from runs: a record of another build is still of this run
// (CheckRecords), but CheckBuilds refuses it, naming the key; one without a build (an
// older soccerbench) is an unknown build; the CPU is never compared.
TEST(BenchTest, CheckBuildsRefusesOtherAndUnknownBuildsButNotOtherCpus) {
  const io::json run = RunIdentity(Short(4));
  auto rec = [&](std::int64_t i, const io::json& r) {
    io::Record x;
    x.run = r;
    x.result.index = i;
    return SourcedRecord{x, "f.jsonl:" + std::to_string(i + 1)};
  };
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const io::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  io::json built = run, old = run, cpu = run;
  built["build"]["flags"] = "-O0";
  old.erase("build");
  cpu["cpu"]["features"]["avx2"] = !run.at("cpu").at("features").value("avx2", false);
  cpu["cpu"]["model"] = "Other CPU";
  const std::vector<SourcedRecord> mixed = {rec(0, run), rec(1, built), rec(2, old), rec(3, cpu)};
  EXPECT_TRUE(CheckRecords(mixed).empty());  // one run, whatever the builds
  EXPECT_EQ(message([&] {
              CheckBuilds({rec(0, run), rec(1, built)});
            }),
            "f.jsonl:2: record of a different build than f.jsonl:1 (run.build.flags: \"" +
                run.at("build").at("flags").get<std::string>() +
                "\" vs \"-O0\"); --allow-mixed-builds accepts it");
  EXPECT_EQ(message([&] {
              CheckBuilds({rec(0, run), rec(1, built)}, &run.at("build"), "this build");
            }),
            "f.jsonl:2: record of a different build than this build (run.build.flags: \"" +
                run.at("build").at("flags").get<std::string>() +
                "\" vs \"-O0\"); --allow-mixed-builds accepts it");
  EXPECT_EQ(message([&] {
              CheckBuilds({rec(2, old), rec(0, run)});
            }),
            "f.jsonl:3: record of an unknown build (no run.build: written before records named "
            "their build); --allow-mixed-builds accepts it");
  EXPECT_EQ(message([&] { CheckBuilds({rec(0, run), rec(3, cpu)}); }), "(no error)");
  // The distinct builds, in order, null for the unknown; none when all are one build.
  EXPECT_EQ(MixedBuilds(mixed),
            (std::vector<io::json>{run.at("build"), built.at("build"), nullptr}));
  EXPECT_TRUE(MixedBuilds({rec(0, run), rec(3, cpu)}).empty());
  EXPECT_TRUE(MixedBuilds({rec(0, run)}, &run.at("build")).empty());
  EXPECT_EQ(MixedBuilds({rec(2, old)}), (std::vector<io::json>{nullptr}));
  EXPECT_EQ(MixedBuilds({rec(1, built)}, &run.at("build")),
            (std::vector<io::json>{run.at("build"), built.at("build")}));
}

TEST(BenchTest, ResumeAfterAKilledWriterGivesTheUninterruptedSummary) {
  const BenchOptions b = Short(6);
  const std::string full = Temp("sb_bench_full.jsonl"), cut = Temp("sb_bench_cut.jsonl");
  std::filesystem::remove(full);
  std::filesystem::remove(cut);
  const BenchFileRun whole = RunBenchToFile(b, full, false);
  EXPECT_EQ(whole.played, 6);
  // What a writer killed during match 3 leaves: two lines and half of a third.
  std::string text;
  {
    std::ifstream in(full, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::size_t end = 0;
  for (int k = 0; k < 2; ++k) end = text.find('\n', end) + 1;
  {
    std::ofstream out(cut, std::ios::binary);
    out << text.substr(0, end + 40);
  }
  EXPECT_THROW(RunBenchToFile(b, cut, /*resume=*/false), io::ConfigError);  // never clobbers
  BenchOptions other = b;
  other.match.latency_ms = 0;
  EXPECT_THROW(RunBenchToFile(other, cut, /*resume=*/true), io::ConfigError);
  const BenchFileRun resumed = RunBenchToFile(b, cut, /*resume=*/true);
  EXPECT_EQ(resumed.reused, 2);
  EXPECT_EQ(resumed.played, 4);
  EXPECT_EQ(ToJson(Summarize(resumed.results)).dump(), ToJson(Summarize(whole.results)).dump());
  // The returned results are the files' records, match by match.
  io::JsonlFile whole_file = io::ReadJsonl(full);
  const io::JsonlFile resumed_file = io::ReadJsonl(cut);
  std::sort(
      whole_file.records.begin(), whole_file.records.end(),
      [](const io::Record& x, const io::Record& y) { return x.result.index < y.result.index; });
  ASSERT_EQ(whole.results.size(), 6u);
  ASSERT_EQ(resumed.results.size(), 6u);
  ASSERT_EQ(whole_file.records.size(), 6u);
  for (std::size_t i = 0; i < whole.results.size(); ++i) {
    const io::Record& w = whole_file.records[i];
    EXPECT_EQ(io::ToJson(io::Record{w.run, whole.results[i]}, false).dump(),
              io::ToJson(w, false).dump())
        << i;
    EXPECT_EQ(io::ToJson(io::Record{w.run, resumed.results[i]}, false).dump(),
              io::ToJson(w, false).dump())
        << i;
  }
  // Resumed file: its records in file order are kept 0, 1 then the played ones.
  std::set<std::int64_t> in_file;
  for (const io::Record& r : resumed_file.records) in_file.insert(r.result.index);
  EXPECT_EQ(in_file.size(), 6u);
  // A second resume has nothing left to play.
  EXPECT_EQ(RunBenchToFile(b, cut, true).played, 0);
  std::filesystem::remove(full);
  std::filesystem::remove(cut);
}

}  // namespace
}  // namespace sb::bench
