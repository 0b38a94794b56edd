// The ablation runner: paired effects against hand-computed contrasts, common seeds in
// every cell, resumable cells tied to their design, shards that merge into the same report.
#include "bench/ablate.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/record.h"
#include "tests/temp_dir_fixture.h"

namespace sb::bench {
namespace {

class AblateTest : public testing_util::TempDirFixture {
 protected:
  io::AblationDesign Design(const std::string& factors, int matches = 4) {
    return io::LoadAblationDesign(Write(
        "d.yaml", "matches: " + std::to_string(matches) + "\nduration_s: 4\nfactors:\n" + factors));
  }
};

TEST_F(AblateTest, EffectsAndInteractionsAreThePairedContrasts) {
  // 2 x 2 design with known cell values per unit: D = 1 + 2a + 3b + 4ab + u (a, b in {0,1}).
  const io::AblationDesign d = Design("  latency_ms: [35, 70]\n  period_ms: [35, 30]\n");
  ASSERT_EQ(d.cells.size(), 4u);
  CellValues v;
  for (std::int64_t u = 0; u < 10; ++u) v.units.push_back(u);
  for (const io::AblationCell& c : d.cells) {
    const double a = c.levels[0], b = c.levels[1];
    std::vector<double> row;
    for (std::int64_t u = 0; u < 10; ++u) {
      // Unit noise shared by every cell (common random numbers) cancels in the contrasts;
      // a small unit-by-a term gives the interval a width.
      row.push_back(1 + 2 * a + 3 * b + 4 * a * b + 10.0 * u + 0.1 * a * (u % 2));
    }
    v.values.push_back(row);
  }
  const nlohmann::ordered_json j = EffectsJson(d, v);
  ASSERT_EQ(j["effects"].size(), 2u);
  // Main effect of a, averaged over b: 2 + 4/2 (+ the mean of 0.1 (u % 2) = 0.05).
  EXPECT_EQ(j["effects"][0]["factor"], "latency_ms");
  EXPECT_NEAR(j["effects"][0]["mean"].get<double>(), 4.05, 1e-12);
  EXPECT_LT(j["effects"][0]["ci95"][0].get<double>(), 4.05);
  EXPECT_GT(j["effects"][0]["ci95"][1].get<double>(), 4.05);
  EXPECT_NEAR(j["effects"][1]["mean"].get<double>(), 3.0 + 2.0, 1e-12);
  EXPECT_EQ(j["effects"][1]["cell_pairs"], 2);
  // The interaction is exactly 4 in every unit: a zero-width interval.
  ASSERT_EQ(j["interactions"].size(), 1u);
  EXPECT_NEAR(j["interactions"][0]["mean"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(j["interactions"][0]["ci95"][0].get<double>(), 4.0, 1e-9);
}

TEST_F(AblateTest, ListedCellsUseOnlyPairsThatDifferInOneFactor) {
  const io::AblationDesign d = io::LoadAblationDesign(Write("d.yaml", R"(
factors:
  latency_ms: [35, 70]
  period_ms: [35, 30]
cells:
  - {latency_ms: 35, period_ms: 35}
  - {latency_ms: 70, period_ms: 35}
  - {latency_ms: 70, period_ms: 30}
)"));
  CellValues v{{0, 1}, {{0, 0}, {5, 7}, {6, 6}}};
  // One pair per factor at most, and a factor with none says so.
  const nlohmann::ordered_json j = EffectsJson(d, v);
  EXPECT_NEAR(j["effects"][0]["mean"].get<double>(), 6.0, 1e-12);  // cell 1 - cell 0
  // period: only the pair at latency 70 differs in it alone (cell 2 - cell 1: +1, -1).
  EXPECT_NEAR(j["effects"][1]["mean"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(j["effects"][1]["cell_pairs"], 1);
  EXPECT_EQ(j["interactions"], nullptr);  // not a full factorial
  const io::AblationDesign lone = io::LoadAblationDesign(Write("lone.yaml", R"(
factors:
  latency_ms: [35, 70]
  period_ms: [35, 30]
cells:
  - {latency_ms: 35, period_ms: 35}
  - {latency_ms: 70, period_ms: 30}
)"));
  const nlohmann::ordered_json none = EffectsJson(lone, CellValues{{0}, {{0}, {1}}});
  EXPECT_EQ(none["effects"][0]["mean"], nullptr);
  EXPECT_TRUE(none["effects"][0].contains("note"));
}

TEST_F(AblateTest, EveryCellPlaysTheSameSeedsAndItsReportCountsItsGoals) {
  AblateOptions a;
  a.design = Design("  latency_ms: [35, 105]\n", 4);
  a.jobs = 2;
  const auto cells = RunAblation(a);
  ASSERT_EQ(cells.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(cells[k].size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(cells[k][i].seed, MatchSeed(a.design.seed, static_cast<std::int64_t>(i)));
      EXPECT_EQ(cells[k][i].swapped, i % 2 == 1);
    }
  }
  // The cells differ (latency changes the play) but share seeds: common random numbers.
  bool differ = false;
  for (std::size_t i = 0; i < 4; ++i)
    differ = differ || cells[0][i].final_hash != cells[1][i].final_hash;
  EXPECT_TRUE(differ);
  const nlohmann::ordered_json r = AblationReport(a.design, cells);
  for (std::size_t k = 0; k < 2; ++k) {
    double gf = 0, ga = 0;
    for (const auto& m : cells[k]) gf += m.home.goals, ga += m.away.goals;
    EXPECT_NEAR(r["cells"][k]["goals_for"]["mean"].get<double>(), gf / 4, 1e-12);
    EXPECT_NEAR(r["cells"][k]["goals_against"]["mean"].get<double>(), ga / 4, 1e-12);
    // 4 matches: no interval, said so.
    EXPECT_TRUE(r["cells"][k]["goals_for"]["ci95"].is_null());
    EXPECT_EQ(r["cells"][k]["goals_for"]["ci_note"], "n too small");
    EXPECT_TRUE(r["cells"][k]["difference"]["ci95"].is_null());
  }
  EXPECT_TRUE(r["effects"][0]["ci95"].is_null());
  EXPECT_EQ(r["effects"][0]["ci_note"], "n too small");
  double eff = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    eff += (cells[1][i].home.goals - cells[1][i].away.goals) -
           (cells[0][i].home.goals - cells[0][i].away.goals);
  }
  EXPECT_NEAR(r["effects"][0]["mean"].get<double>(), eff / 4, 1e-12);
  // A cell is a plain bench of its options: the same matches as RunBench on them.
  const auto alone = RunBench(CellBench(a, 1));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(alone[i].final_hash, cells[1][i].final_hash);
}

TEST_F(AblateTest, AnInterruptedRunResumesCellByCellAndAnotherDesignIsRefused) {
  AblateOptions a;
  a.design = Design("  latency_ms: [35, 105]\n", 4);
  a.out_dir = (dir_ / "out").string();
  const auto whole = RunAblation(a);
  // Without --resume the folder is never overwritten.
  EXPECT_THROW(RunAblation(a), io::ConfigError);
  // Cut the second cell's file after its first record (a killed run), then resume.
  const std::string f = CellFile(a, 1);
  std::string first;
  {
    std::ifstream in(f);
    std::getline(in, first);
  }
  std::ofstream(f, std::ios::trunc) << first << "\n{\"partial";
  a.resume = true;
  const auto resumed = RunAblation(a);
  EXPECT_EQ(AblationReport(a.design, resumed).dump(), AblationReport(a.design, whole).dump());
  // Another design's cells never go into this folder.
  AblateOptions b = a;
  b.design = io::LoadAblationDesign(
      Write("other.yaml", "matches: 4\nduration_s: 4\nfactors:\n  latency_ms: [35, 70]\n"));
  try {
    RunAblation(b);
    FAIL();
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another design"), std::string::npos) << e.what();
  }
}

TEST_F(AblateTest, ShardsMergeIntoTheUnshardedReport) {
  AblateOptions a;
  a.design = Design("  latency_ms: [35, 105]\n", 8);
  const auto whole = RunAblation(a);
  std::vector<SourcedRecord> all;
  a.out_dir = (dir_ / "shards").string();
  for (int s = 0; s < 2; ++s) {
    AblateOptions sh = a;
    sh.shard_index = s;
    sh.shard_count = 2;
    RunAblation(sh);
    for (std::size_t k = 0; k < 2; ++k) {
      AddSourcedRecords(io::ReadJsonl(CellFile(sh, k)), CellFile(sh, k), &all);
    }
  }
  std::vector<std::vector<std::int64_t>> missing;
  const auto merged = GroupAblationRecords(a, all, &missing);
  EXPECT_TRUE(missing[0].empty() && missing[1].empty());
  EXPECT_EQ(AblationReport(a.design, merged).dump(), AblationReport(a.design, whole).dump());
  // Half the records: the other shard's matches are missing, not silently dropped.
  all.resize(all.size() / 2);
  GroupAblationRecords(a, all, &missing);
  EXPECT_EQ(missing[0].size() + missing[1].size(), 8u);
}

}  // namespace
}  // namespace sb::bench
