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
