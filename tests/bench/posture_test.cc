#include "bench/posture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "controller/fuzzy_shape.h"
#include "controller/motion.h"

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

// The issue's test that every input matters: sharing one theta_r row across the grid
// (the rows of targets behind made alike), or narrowing Near to the old 1.00-1.05 cm step,
// changes the measured time to posture on the same placements.
TEST(PostureDrillTest, ThetaRRowsAndTheNearBandChangeTheTimeToPosture) {
  std::string shared = controller::EmbeddedFll();
  for (const char* cell :
       {"theta_r is N180 and theta_t is N180", "theta_r is N180 and theta_t is P180",
        "theta_r is P180 and theta_t is N180", "theta_r is P180 and theta_t is P180"}) {
    const std::string from = std::string(cell) + " then left is forward and right is forward";
    const std::size_t at = shared.find(from);
    ASSERT_NE(at, std::string::npos) << cell;
    shared.replace(at, from.size(),
                   std::string(cell) + " then left is backward and right is backward");
  }
  // The task's arrival at 1 cm instead of 1.7 (the fuzzy rule base's Near follows it).
  match::ControllerSettings near_1cm;
  near_1cm.arrival.radius_cm = 1.00;
  match::ControllerSettings shared_rows;
  shared_rows.rules = controller::RuleBase{shared, "shared", false};
  PostureOptions d = Drill(Plant::kKinematic, 100);
  d.jobs = 2;
  d.entries = {{"shipped", match::ControllerKind::kFuzzy, {}},
               {"shared-rows", match::ControllerKind::kFuzzy, shared_rows},
               {"near-1cm", match::ControllerKind::kFuzzy, near_1cm}};
  const auto r = RunPostureDrill(d);
  int rows_differ = 0;
  std::vector<double> shipped, near;
  for (int k = 0; k < d.trials; ++k) {
    rows_differ += std::fabs(r[0][k].time_s - r[1][k].time_s) > 1e-6 ? 1 : 0;
    shipped.push_back(r[0][k].time_s);
    near.push_back(r[2][k].time_s);
  }
  // Only targets behind with the desired heading opposite take the other direction.
  EXPECT_GE(rows_differ, 3);
  // Turning from 1.7 cm instead of 1 cm is faster on these placements, beyond doubt.
  const MeanCi diff = PairedDifference(shipped, near);
  EXPECT_LT(diff.hi, 0.0) << diff.mean;
}

}  // namespace
}  // namespace sb::bench
