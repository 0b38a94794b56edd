#include "common/landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/angle.h"

namespace sb {
namespace {

// The renderer's calibration targets as they were listed before the named table
// (order and values pinned: fitted calibrations and match hashes depend on them).
std::vector<Vec3> PinnedTargets(const FieldGeometry& f) {
  std::vector<Vec3> pts;
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal();
  const double c = f.corner_m, h = f.wall_height_m, r = f.center_circle_radius_m;
  const double ad = f.goal_area_depth_m, aw = 0.5 * f.goal_area_width_m;
  pts.push_back({0, 0, 0});
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4.0;
    pts.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  for (double sy : {-1.0, 1.0}) pts.push_back({0, sy * hw, 0});
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      pts.push_back({sx * hl, sy * hg, 0});
      pts.push_back({sx * hl, sy * hg, h});
      pts.push_back({sx * (hl + f.goal_depth_m), sy * hg, 0});
      pts.push_back({sx * hl, sy * aw, 0});
      pts.push_back({sx * (hl - ad), sy * aw, 0});
      pts.push_back({sx * hl, sy * (hw - c), 0});
      pts.push_back({sx * (hl - c), sy * hw, 0});
      pts.push_back({sx * hl, sy * (hw - c), h});
      pts.push_back({sx * (hl - c), sy * hw, h});
    }
  }
  return pts;
}

TEST(Landmarks, CalibrationTargetsKeepTheirOrderAndValues) {
  FieldGeometry odd;  // not the default, so no value is right by accident
  odd.length_m = 2.2;
  odd.width_m = 1.8;
  odd.wall_height_m = 0.07;
  for (const FieldGeometry& f : {FieldGeometry{}, odd}) {
    std::vector<Vec3> targets;
    for (const NamedLandmark& l : FieldLandmarks(f)) {
      if (l.calibration_target) targets.push_back(l.point);
    }
    EXPECT_EQ(targets, PinnedTargets(f));
  }
}

TEST(Landmarks, NamesAreUniqueAndResolveToTheirPlaces) {
  const FieldGeometry f;
  const auto table = FieldLandmarks(f);
  std::set<std::string> names;
  for (const auto& l : table) EXPECT_TRUE(names.insert(l.name).second) << l.name;
  auto at = [&](const char* name) {
    const NamedLandmark* l = FindLandmark(table, name);
    EXPECT_NE(l, nullptr) << name;
    return l ? l->point : Vec3{1e9, 1e9, 1e9};
  };
  EXPECT_EQ(at("centre_spot"), (Vec3{0, 0, 0}));
  EXPECT_EQ(at("field_corner_top_left"), (Vec3{-0.75, 0.65, 0}));
  EXPECT_EQ(at("field_corner_bottom_right_wall_top"), (Vec3{0.75, -0.65, 0.05}));
  EXPECT_EQ(at("goal_post_top_right"), (Vec3{0.75, 0.20, 0}));
  EXPECT_EQ(at("goal_post_bottom_left_wall_top"), (Vec3{-0.75, -0.20, 0.05}));
  EXPECT_EQ(at("goal_area_corner_top_left"), (Vec3{-0.75 + 0.15, 0.35, 0}));
  EXPECT_EQ(at("free_ball_bottom_right"), (Vec3{0.375, -0.40, 0}));
  EXPECT_EQ(at("penalty_mark_left"), (Vec3{-0.375, 0, 0}));
  EXPECT_EQ(at("corner_triangle_top_right_side"), (Vec3{0.75 - 0.07, 0.65, 0}));
  const Vec3 top = at("centre_circle_top");
  EXPECT_NEAR(top.x, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(top.y, 0.20);
  EXPECT_EQ(FindLandmark(table, "centre"), nullptr);
}

TEST(Landmarks, CloseNamesRankTheTypoFirst) {
  const auto table = FieldLandmarks(FieldGeometry{});
  const auto close = CloseLandmarkNames(table, "goal_post_top_lft");
  ASSERT_EQ(close.size(), 3u);
  EXPECT_EQ(close[0], "goal_post_top_left");
}

}  // namespace
}  // namespace sb
