#include "bench/summary.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/files.h"
#include "io/record.h"

namespace sb::bench {
namespace {

using match::ControllerKind;
using match::Mode;

MatchResult Record(std::int64_t index, int home_goals, int away_goals) {
  MatchResult r;
  r.index = index;
  r.seed = 1000 + index;
  r.duration_s = 60;
  r.mode = Mode::kTruth;
  r.swapped = index % 2 == 1;
  r.home.controller = ControllerKind::kFuzzy;
  r.home.goals = home_goals;
  r.home.shots = home_goals + 2;
  r.home.shots_on_target = home_goals + 1;
  r.home.time_to_first_shot_s = 3.5;
  r.home.possession = 0.6;
  r.away.controller = ControllerKind::kProportional;
  r.away.color = TeamColor::kBlue;
  r.away.attack_sign = -1;
  r.away.goals = away_goals;
  r.away.shots = away_goals;
  r.away.possession = 0.4;
  r.frames = 1715;
  r.goals.push_back({1.25, TeamColor::kYellow, {0.76, 0.01}});
  r.vision.ball_mm = {10, 1.5, 2.5, 3.0};
  r.predictor_mm = {9, 4.0, 6.0, 9.0};
  r.final_hash = 0x123456789abcdefull + index;
  r.half_kickoffs = {index % 2 ? TeamColor::kBlue : TeamColor::kYellow,
                     index % 2 ? TeamColor::kYellow : TeamColor::kBlue};
  r.timing.wall_s = 0.1 * index;  // timing differs run to run
  r.timing.realtime_factor = 600;
  return r;
}

TEST(SummaryTest, ShardedRecordsGiveTheSameSummaryAsOneRun) {
  std::vector<MatchResult> all;
  const int gh[] = {2, 0, 3, 1, 1, 4, 0};
  const int ga[] = {1, 0, 2, 2, 1, 0, 1};
  for (int i = 0; i < 7; ++i) all.push_back(Record(i, gh[i], ga[i]));
  const std::string one = ToJson(Summarize(all)).dump();
  // Shards 0/3, 1/3, 2/3 in any order, through JSONL files.
  const auto dir = std::filesystem::temp_directory_path() / "sb_summary_test";
  std::filesystem::create_directories(dir);
  std::vector<MatchResult> merged;
  for (int s : {2, 0, 1}) {
    std::string text;
    for (int i = s; i < 7; i += 3) {
      io::Record r;
      r.run = {{"duration_s", 60.0}, {"mode", "truth"}, {"matches", 7}};  // as bench writes
      r.result = all[i];
      r.result.timing.wall_s = 5.0 + i;  // a different machine
      text += io::JsonlLine(r);
    }
    const std::string path = (dir / ("shard" + std::to_string(s) + ".jsonl")).string();
    io::WriteFileAtomic(path, text);
    for (const auto& r : io::ReadJsonl(path).records) merged.push_back(r.result);
  }
  EXPECT_EQ(ToJson(Summarize(merged)).dump(), one);
  std::filesystem::remove_all(dir);
}

TEST(SummaryTest, SummaryFiguresByHand) {
  std::vector<MatchResult> all = {Record(0, 5, 4), Record(1, 6, 5), Record(2, 3, 2),
                                  Record(3, 7, 4)};
  const BenchSummary s = Summarize(all);
  EXPECT_EQ(s.matches, 4);
  EXPECT_EQ(s.home.goals, 21);
  EXPECT_EQ(s.away.goals, 15);
  EXPECT_DOUBLE_EQ(s.home.goals_per_match.mean, 5.25);
  EXPECT_DOUBLE_EQ(s.difference.mean, 1.5);
  EXPECT_EQ(s.home_wdl.wins, 4);
  EXPECT_EQ(s.home.shots, 21 + 8);
  EXPECT_NEAR(s.home.shot_accuracy, 25.0 / 29.0, 1e-12);
  EXPECT_TRUE(s.missing.empty());
  EXPECT_EQ(s.home.halves_kicked_off, 4);
  EXPECT_EQ(s.away.halves_kicked_off, 4);
}

TEST(SummaryTest, GoalIntervalsAreExactPoissonAndNeverNegative) {
  // Ten matches, home 1 goal in each (no spread: Garwood(10) / 10), away a goal in one
  // only (s^2 = 0.1 = the mean: Garwood(1) / 10; a t-interval would go below 0).
  std::vector<MatchResult> all;
  for (int i = 0; i < 10; ++i) all.push_back(Record(i, 1, i == 3 ? 1 : 0));
  const BenchSummary s = Summarize(all);
  EXPECT_TRUE(s.home.goals_per_match.shown);
  EXPECT_NEAR(s.home.goals_per_match.lo, 0.4795, 1e-4);
  EXPECT_NEAR(s.home.goals_per_match.hi, 1.8390, 1e-4);
  EXPECT_NEAR(s.away.goals_per_match.lo, 0.00253, 1e-5);
  EXPECT_NEAR(s.away.goals_per_match.hi, 0.5572, 1e-4);
  const auto j = ToJson(s);
  EXPECT_EQ(j["away"]["goals_per_match"]["ci_method"], "quasi_poisson_exact");
  EXPECT_NEAR(j["away"]["goals_per_match"]["ci95"][0].get<double>(), 0.00253, 1e-5);
  EXPECT_EQ(j["difference_home_minus_away"]["ci_method"], "paired_t");
  EXPECT_FALSE(j.contains("ci_note"));
  EXPECT_EQ(j["partial"], false);
  EXPECT_EQ(j["missing"], 0);
  // The text: every figure the README lists, with units, in words, no JSON.
  const std::string t = HumanSummary(s);
  EXPECT_NE(t.find("10 matches of 60 s, truth mode"), std::string::npos) << t;
  EXPECT_NE(t.find("1.00 [0.48, 1.84]"), std::string::npos) << t;
  EXPECT_NE(t.find("0.10 [0.00, 0.56]"), std::string::npos) << t;
  for (const char* word : {"goals/match", "accuracy", "conversion", "possession", "kick-offs",
                           "Home won 9, drew 1 and lost 0 of 10 matches."}) {
    EXPECT_NE(t.find(word), std::string::npos) << word << "\n" << t;
  }
  // Home: 10 goals of 30 shots (conversion 33.3 %), 20 on target (accuracy 66.7 %),
  // possession 60 %, 10 halves kicked off.
  EXPECT_NE(t.find("66.7 %"), std::string::npos) << t;
  EXPECT_NE(t.find("33.3 %"), std::string::npos) << t;
  EXPECT_NE(t.find("60.0 %"), std::string::npos) << t;
  EXPECT_EQ(t.find('{'), std::string::npos) << t;
}

TEST(SummaryTest, BelowTenMatchesTheIntervalIsNTooSmall) {
  std::vector<MatchResult> all;
  for (int i = 0; i < 9; ++i) all.push_back(Record(i, i % 3, 1));
  BenchSummary s = Summarize(all);
  EXPECT_FALSE(s.home.goals_per_match.shown);
  EXPECT_FALSE(s.difference.shown);
  const auto j = ToJson(s);
  for (const auto& k : {j["home"]["goals_per_match"], j["away"]["goals_per_match"],
                        j["difference_home_minus_away"]}) {
    EXPECT_TRUE(k["ci95"].is_null()) << k;
    EXPECT_EQ(k["ci_note"], "n too small") << k;
    EXPECT_EQ(k["n"], 9) << k;
  }
  const std::string t = HumanSummary(s);
  EXPECT_NE(t.find("1.00 (n too small)"), std::string::npos) << t;
  EXPECT_NE(t.find("Home - away: +0.00 (n too small) goals/match"), std::string::npos) << t;
  EXPECT_EQ(t.find("[0.00, 0.00]"), std::string::npos) << t;
  // A partial summary says so, in the JSON and the text.
  s.missing = {9, 10};
  s.partial = true;
  EXPECT_EQ(ToJson(s)["partial"], true);
  EXPECT_EQ(ToJson(s)["missing"], 2);
  EXPECT_NE(HumanSummary(s).find("(partial: 2 of the run's matches missing)"), std::string::npos);
}

TEST(SummaryTest, DuplicatesAndMixedRecordsAreRefused) {
  EXPECT_THROW(Summarize({Record(0, 1, 0), Record(0, 1, 0)}), std::invalid_argument);
  EXPECT_THROW(Summarize(std::vector<MatchResult>{}), std::invalid_argument);
  MatchResult other = Record(1, 0, 0);
  other.duration_s = 300;
  EXPECT_THROW(Summarize({Record(0, 1, 0), other}), std::invalid_argument);
}

TEST(SummaryTest, ParseShard) {
  EXPECT_EQ(ParseShard("0/2"), (std::pair<int, int>{0, 2}));
  EXPECT_EQ(ParseShard("3/4"), (std::pair<int, int>{3, 4}));
  EXPECT_THROW(ParseShard("2/2"), std::invalid_argument);
  EXPECT_THROW(ParseShard("1"), std::invalid_argument);
  EXPECT_THROW(ParseShard("a/b"), std::invalid_argument);
  EXPECT_THROW(ParseShard("1/2x"), std::invalid_argument);
}

}  // namespace
}  // namespace sb::bench
