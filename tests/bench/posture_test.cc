#include "bench/posture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"

namespace sb::bench {
namespace {

PostureOptions Drill(Plant plant, int trials) {
  PostureOptions d;
  d.plant = plant;
  d.trials = trials;
  d.seed = 3;
  d.entries = PaperEntries();
  d.base.mode = match::Mode::kTruth;
  return d;
}

TEST(PostureDrillTest, PlacementsAreOnThePitchApartAndReproducible) {
  for (int k = 0; k < 200; ++k) {
    const auto [s, t] = PostureTrialPlacement(9, k);
    EXPECT_LE(std::fabs(s.x), 0.65);
    EXPECT_LE(std::fabs(s.y), 0.55);
    EXPECT_LE(std::fabs(t.x), 0.55);
    EXPECT_LE(std::fabs(t.y), 0.45);
    EXPECT_GE(std::hypot(s.x - t.x, s.y - t.y), 0.10);
    EXPECT_EQ(PostureTrialPlacement(9, k), PostureTrialPlacement(9, k));
  }
  EXPECT_NE(PostureTrialPlacement(9, 0), PostureTrialPlacement(10, 0));
}

// Reached trials end inside the tolerance, failures count at the limit, and a limit too
// short for any trial (>= 10 cm at <= 1.2 m/s plus 0.5 s settling) fails them all.
TEST(PostureDrillTest, TimesAreBoundedAndFailuresCountAtTheLimit) {
  PostureOptions d = Drill(Plant::kKinematic, 30);
  const auto r = RunPostureDrill(d);
  ASSERT_EQ(r.size(), 2u);
  for (const auto& entry : r) {
    ASSERT_EQ(entry.size(), 30u);
    for (const PostureTrial& t : entry) {
      EXPECT_GT(t.time_s, 0.0);
      EXPECT_LE(t.time_s, d.time_limit_s);
      if (t.reached) {
        EXPECT_LT(t.final_pos_err_mm, 20.0);
        EXPECT_LT(t.final_heading_err_deg, 5.0);
      } else {
        EXPECT_DOUBLE_EQ(t.time_s, d.time_limit_s);
      }
    }
  }
  d.time_limit_s = 0.55;
  for (const auto& entry : RunPostureDrill(d)) {
    for (const PostureTrial& t : entry) EXPECT_FALSE(t.reached);
  }
}

TEST(PostureDrillTest, DynamicPlantRunsTheRealLoopDeterministically) {
  PostureOptions d = Drill(Plant::kDynamic, 6);
  d.jobs = 2;
  const auto a = RunPostureDrill(d);
  d.jobs = 1;
  const auto b = RunPostureDrill(d);
  for (std::size_t e = 0; e < a.size(); ++e) {
    for (std::size_t k = 0; k < a[e].size(); ++k) {
      EXPECT_EQ(a[e][k].time_s, b[e][k].time_s);
      EXPECT_EQ(a[e][k].final_pos_err_mm, b[e][k].final_pos_err_mm);
    }
  }
  int reached = 0;
  for (const auto& entry : a) {
    for (const PostureTrial& t : entry) reached += t.reached ? 1 : 0;
  }
  EXPECT_GE(reached, 6);  // most of 12 trials settle within 8 s
}

TEST(PostureDrillTest, JsonHasTheIssuesShape) {
  PostureOptions d = Drill(Plant::kKinematic, 20);
  const auto j = PostureJson(d, RunPostureDrill(d));
  for (const char* c : {"fuzzy", "proportional"}) {
    ASSERT_TRUE(j.contains(c)) << c;
    const auto& x = j[c];
    EXPECT_TRUE(x["time_to_posture_s"].contains("p50"));
    EXPECT_TRUE(x["time_to_posture_s"].contains("p90"));
    EXPECT_EQ(x["time_to_posture_s"]["p50_ci"].size(), 2u);
    EXPECT_LE(x["time_to_posture_s"]["p50_ci"][0].get<double>(),
              x["time_to_posture_s"]["p50"].get<double>());
    EXPECT_TRUE(x.contains("success_rate"));
    EXPECT_TRUE(x["final_position_error_mm"].contains("p90"));
    EXPECT_TRUE(x["final_heading_error_deg"].contains("p50"));
  }
  EXPECT_EQ(j["paired_difference_s"]["ci"].size(), 2u);
  EXPECT_EQ(j["plant"], "kinematic");
}

// The gains reach the drill: halving k_d slows the approach.
TEST(PostureDrillTest, GainsChangeTheOutcome) {
  PostureOptions d = Drill(Plant::kKinematic, 20);
  d.entries.resize(1);
  DrillEntry slow = d.entries[0];
  slow.label = "slow";
  slow.settings.gains.k_d = 0.425;
  d.entries.push_back(slow);
  const auto j = PostureJson(d, RunPostureDrill(d));
  EXPECT_LT(j["paired_difference_s"]["mean"].get<double>(), -0.3);  // fuzzy - slow < 0
}

}  // namespace
}  // namespace sb::bench
