// The rendered picture agrees with the projection: ball centroid, patch
// heading, painted landmarks.

#include "sim/camera/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "common/angle.h"
#include "tests/camera/test_util.h"

namespace sb::camera {
namespace {

using testing::BallOnly;
using testing::CleanConfig;
using testing::FindBlob;
using testing::IsOrange;

TEST(Renderer, FrameIsBgr640x480StampedWithTheTick) {
  Renderer r(CleanConfig(), 1);
  WorldState s = BallOnly(0, 0);
  s.tick = 1234;
  const Frame f = r.Render(s);
  EXPECT_EQ(f.bgr.cols, 640);
  EXPECT_EQ(f.bgr.rows, 480);
  EXPECT_EQ(f.bgr.type(), CV_8UC3);
  EXPECT_EQ(f.capture_tick, 1234);
  EXPECT_FALSE(f.dropped);
}

TEST(Renderer, BallCentroidWithinHalfPixelOfProjection) {
  Renderer r(CleanConfig(), 1);
  const double rad = r.config().ball.radius_m;
  for (const Vec2 p :
       {Vec2{0, 0}, Vec2{0.31, 0.17}, Vec2{-0.62, 0.5}, Vec2{0.7, -0.58}, Vec2{-0.013, -0.4}}) {
    const Frame f = r.Render(BallOnly(p.x, p.y));
    const testing::Blob b = FindBlob(f.bgr, IsOrange);
    const cv::Point2d want = r.Project({p.x, p.y, rad});
    ASSERT_GT(b.count, 50) << p.x << "," << p.y;
    EXPECT_NEAR(b.centroid.x, want.x, 0.5) << p.x << "," << p.y;
    EXPECT_NEAR(b.centroid.y, want.y, 0.5) << p.x << "," << p.y;
  }
}

TEST(Renderer, BallIsShaded) {
  Renderer r(CleanConfig(), 1);
  const Frame f = r.Render(BallOnly(0.2, 0.1));
  const testing::Blob b = FindBlob(f.bgr, IsOrange);
  int lo = 255, hi = 0;
  for (int v = b.box.y; v < b.box.y + b.box.height; ++v) {
    for (int u = b.box.x; u < b.box.x + b.box.width; ++u) {
      const cv::Vec3b p = f.bgr.at<cv::Vec3b>(v, u);
      if (!IsOrange(p)) continue;
      lo = std::min(lo, static_cast<int>(p[2]));
      hi = std::max(hi, static_cast<int>(p[2]));
    }
  }
  EXPECT_GT(hi - lo, 60);  // lit top vs darker rim
}

TEST(Renderer, HeadingRecoveredFromPatchesWithinOneDegree) {
  Renderer r(CleanConfig(), 1);
  const Palette& pal = r.config().palette;
  int checked = 0;
  for (int index = 0; index < kNumRobots; ++index) {
    for (double deg : {0.0, 33.0, 90.0, 141.0, -172.0, -60.0}) {
      WorldState s = BallOnly(0.0, -0.55);
      const RobotId id = RobotAt(index);
      RobotState& rs = s.robots[index];
      rs.active = true;
      rs.pose = {-0.45 + 0.18 * index, 0.25 - 0.1 * index, DegToRad(deg)};
      const Frame f = r.Render(s);
      const cv::Vec3b team = *pal.Find(TeamName(id.team));
      const cv::Vec3b mark = *pal.Find(r.config().patterns[0].ids[id.id][0].color);
      // Look only around this robot's top (the ball's dark rim is reddish too).
      const cv::Point2d top = r.Project({rs.pose.x, rs.pose.y, r.config().robot.size_m});
      const cv::Rect around(static_cast<int>(top.x) - 20, static_cast<int>(top.y) - 20, 41, 41);
      double tm = 0, im = 0;
      const cv::Point2d tc = testing::WeightedCentroid(f.bgr, team, around, &tm);
      const cv::Point2d ic = testing::WeightedCentroid(f.bgr, mark, around, &im);
      ASSERT_GT(tm, 50);  // a 3 cm patch is ~10 x 10 px
      ASSERT_GT(im, 50);
      // Image v points along world -y for the overhead camera.
      const double heading = std::atan2(-(ic.y - tc.y), ic.x - tc.x);
      EXPECT_LT(std::abs(RadToDeg(WrapAngle(heading - DegToRad(deg)))), 1.0)
          << "robot " << index << " at " << deg << " deg";
      // The midpoint of the patches is the top centre of the robot.
      EXPECT_NEAR(0.5 * (tc.x + ic.x), top.x, 0.5);
      EXPECT_NEAR(0.5 * (tc.y + ic.y), top.y, 0.5);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 36);
}

TEST(Renderer, RobotTopOccludesFloorAndSidesShowParallax) {
  // A robot near the image edge: its top (7.5 cm up) projects further out
  // than its footprint, and its side shows between them.
  Renderer r(CleanConfig(), 1);
  WorldState s = BallOnly(0, 0);
  s.robots[0].active = true;
  s.robots[0].pose = {0.6, 0.0, 0.0};
  const Frame f = r.Render(s);
  const cv::Point2d top = r.Project({0.6, 0.0, 0.075});
  const cv::Point2d foot = r.Project({0.6, 0.0, 0.0});
  EXPECT_GT(top.x - foot.x, 5.0);
  // Just outside the top face, towards the centre: the grey side of the body.
  const cv::Point2d side = r.Project({0.6 - 0.0375, 0.0, 0.03});
  const cv::Vec3b p = f.bgr.at<cv::Vec3b>(static_cast<int>(std::lround(side.y)),
                                          static_cast<int>(std::lround(side.x)));
  EXPECT_GT(p[0], 20);
  EXPECT_NEAR(p[0], p[2], 5);  // grey
}

TEST(Renderer, PaintedLandmarksSitAtTheirProjectedPixels) {
  for (bool distorted : {false, true}) {
    CameraConfig c = CleanConfig();
    if (distorted) {
      c.model.k1 = -0.18;
      c.model.k2 = 0.04;
      c.model.tilt_deg = 6;
      c.model.yaw_deg = 3;
    }
    Renderer r(c, 1);
    const cv::Mat& bg = r.background();
    const double rad = c.field.center_circle_radius_m;
    // Centre line x centre circle, centre spot on the centre line, goal-area corners.
    const double ax = c.field.HalfLength() - c.field.goal_area_depth_m;
    const double ay = 0.5 * c.field.goal_area_width_m;
    for (const Vec3 w : {Vec3{0, rad, 0}, Vec3{0, -rad, 0}, Vec3{0, 0, 0}, Vec3{ax, ay, 0},
                         Vec3{-ax, -ay, 0}, Vec3{rad, 0, 0}}) {
      const cv::Point2d px = r.Project(w);
      const int u = static_cast<int>(std::lround(px.x)), v = static_cast<int>(std::lround(px.y));
      int best = 0;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du)
          best = std::max(best, int{bg.at<cv::Vec3b>(v + dv, u + du)[1]});
      }
      EXPECT_GT(best, 150) << "landmark " << w.x << "," << w.y << " distorted " << distorted;
      // Away from the lines the field is black.
      const cv::Point2d off = r.Project({w.x + 0.03, w.y + 0.03, 0});
      EXPECT_LT(bg.at<cv::Vec3b>(static_cast<int>(std::lround(off.y)),
                                 static_cast<int>(std::lround(off.x)))[1],
                30);
    }
  }
}

TEST(Renderer, CalibrationTargetsAreInsideTheImageWithExactPixels) {
  CameraConfig c = CleanConfig();
  Renderer r(c, 1);
  const auto pts = CalibrationTargets(r);
  // The default view shows every landmark.
  EXPECT_EQ(pts.size(), LandmarkPoints(c.field).size());
  EXPECT_GE(pts.size(), 40u);
  for (const CalibrationPoint& p : pts) {
    const cv::Point2d px = r.Project({p.x, p.y, p.z});
    EXPECT_EQ(px.x, p.u);
    EXPECT_EQ(px.y, p.v);
    EXPECT_GE(p.u, 0);
    EXPECT_LE(p.u, 639);
    EXPECT_GE(p.v, 0);
    EXPECT_LE(p.v, 479);
  }
  // A narrow view keeps only the points it sees.
  c.model.fov_y_deg = 20;
  Renderer narrow(c, 1);
  const auto few = CalibrationTargets(narrow);
  EXPECT_LT(few.size(), pts.size());
  EXPECT_GT(few.size(), 0u);
  for (const CalibrationPoint& p : few) {
    EXPECT_TRUE(p.u >= 0 && p.u <= 639 && p.v >= 0 && p.v <= 479);
  }
}

TEST(Renderer, RejectsNonFiniteState) {
  Renderer r(CleanConfig(), 1);
  WorldState s = BallOnly(0, 0);
  s.ball.pos.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(r.Render(s), std::invalid_argument);
  s = BallOnly(0, 0);
  s.robots[2].active = true;
  s.robots[2].pose.theta = std::numeric_limits<double>::infinity();
  EXPECT_THROW(r.Render(s), std::invalid_argument);
}

TEST(Renderer, InactiveRobotsAreNotDrawn) {
  Renderer r(CleanConfig(), 1);
  const Frame empty = r.Render(BallOnly(0.5, 0.5));
  WorldState s = BallOnly(0.5, 0.5);
  s.robots[1].pose = {0.0, 0.0, 0.0};  // inactive
  EXPECT_EQ(cv::norm(empty.bgr, r.Render(s).bgr, cv::NORM_INF), 0.0);
  s.robots[1].active = true;
  EXPECT_GT(cv::norm(empty.bgr, r.Render(s).bgr, cv::NORM_INF), 100.0);
}

TEST(Renderer, ASharedStaticSceneGivesTheBytesOfAPrivateOne) {
  CameraConfig c;  // default imperfections: noise, flicker, vignetting, blur
  const auto scene = BuildStaticScene(c);
  Renderer own(c, 5), shared_a(c, 5, scene), shared_b(c, 6, scene);
  WorldState s = BallOnly(0.2, -0.1);
  s.robots[0].active = true;
  s.robots[0].pose = {-0.3, 0.2, 0.4};
  s.robots[0].twist = {0.5, 0.1, 2.0};
  s.ball.vel = {1.0, 0.5};
  for (std::int64_t tick : {0, 35, 70}) {
    s.tick = tick;
    const Frame f = own.Render(s);
    EXPECT_EQ(cv::norm(f.bgr, shared_a.Render(s).bgr, cv::NORM_INF), 0.0) << tick;
    EXPECT_GT(cv::norm(f.bgr, shared_b.Render(s).bgr, cv::NORM_INF), 0.0) << tick;  // own seed
  }
  EXPECT_EQ(&shared_a.background(), &shared_b.background());  // one picture, not a copy
}

TEST(Renderer, AStaticSceneOfAnotherConfigIsRefused) {
  CameraConfig c;
  const auto scene = BuildStaticScene(c);
  CameraConfig tilted = c;
  tilted.model.tilt_deg = 3;
  EXPECT_THROW(Renderer(tilted, 1, scene), std::invalid_argument);
  CameraConfig flicker = c;  // drawn per frame: the scene still fits
  flicker.imperfections.flicker = 0.1;
  EXPECT_NO_THROW(Renderer(flicker, 1, scene));
  EXPECT_NE(StaticSceneKey(c), StaticSceneKey(tilted));
  EXPECT_EQ(StaticSceneKey(c), StaticSceneKey(flicker));
}

// Every pixel a windowed render fills equals the full render's (default
// imperfections: noise, flicker, vignetting, blur), and a body reaching a
// window is filled whole even where it leaves the window.
TEST(Renderer, WindowedPixelsAreTheFullRendersAndBodiesAreWhole) {
  CameraConfig c;
  Renderer r(c, 3);
  WorldState s = BallOnly(0.1, 0.05);
  s.robots[0].active = true;
  s.robots[0].pose = {-0.4, 0.3, 0.7};
  s.robots[0].twist = {0.6, -0.2, 3.0};
  s.robots[1].active = true;
  s.robots[1].pose = {0.45, -0.35, -1.2};
  s.ball.vel = {1.2, -0.6};
  s.tick = 700;
  const Frame full = r.Render(s);
  const cv::Point2d robot = r.Project({-0.4, 0.3, 0.075});
  // A window touching only the robot's left edge, and one on the ball.
  const cv::Point2d ball = r.Project({0.1, 0.05, 0.02});
  const std::vector<cv::Rect> windows = {
      cv::Rect(static_cast<int>(robot.x) - 30, static_cast<int>(robot.y) - 2, 20, 4),
      cv::Rect(static_cast<int>(ball.x) - 10, static_cast<int>(ball.y) - 10, 20, 20)};
  const Frame part = r.RenderWindows(s, windows);
  ASSERT_FALSE(part.valid.all());
  int checked = 0;
  for (int v = 0; v < full.bgr.rows; ++v) {
    for (int u = 0; u < full.bgr.cols; ++u) {
      if (!part.valid.Covers(u, v)) continue;
      ASSERT_EQ(part.bgr.at<cv::Vec3b>(v, u), full.bgr.at<cv::Vec3b>(v, u)) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
  EXPECT_LT(part.valid.count(), part.valid.cols() * part.valid.rows() / 4);
  // The robot's whole box, not just the sliver in the window; robot 1 is not reached.
  EXPECT_TRUE(part.valid.Covers(static_cast<int>(robot.x), static_cast<int>(robot.y)));
  EXPECT_TRUE(part.valid.Covers(static_cast<int>(robot.x) + 12, static_cast<int>(robot.y) + 12));
  const cv::Point2d other = r.Project({0.45, -0.35, 0.075});
  EXPECT_FALSE(part.valid.Covers(static_cast<int>(other.x), static_cast<int>(other.y)));
}

// The renderer writes into the last frame's buffer once its caller has let go of
// it, and never into a frame somebody still holds. The 0.9 MB block taken between
// the renders would get the freed buffer back from malloc if the renderer had let
// it go too, so the first check fails without the reuse.
TEST(Renderer, ALetGoFrameBufferIsReusedAndAKeptOneIsNeverOverwritten) {
  CameraConfig c;  // default imperfections: noise, flicker, blur
  Renderer r(c, 5);
  Renderer fresh(c, 5);
  WorldState s1 = BallOnly(0.1, 0.05), s2 = BallOnly(-0.3, 0.2);
  s1.tick = 40;
  s2.tick = 41;
  s2.robots[0].active = true;
  s2.robots[0].pose = {0.2, -0.1, 0.4};
  const std::uint8_t* first = nullptr;
  {
    const Frame f = r.Render(s1);
    first = f.bgr.data;
  }
  const cv::Mat blocker(480, 640, CV_8UC3, cv::Scalar(1, 2, 3));
  {
    const Frame f = r.Render(s2);
    EXPECT_EQ(f.bgr.data, first);
    EXPECT_EQ(cv::norm(f.bgr, fresh.Render(s2).bgr, cv::NORM_INF), 0.0);
  }
  const Frame kept = r.Render(s1);
  const cv::Mat copy = kept.bgr.clone();
  const std::vector<cv::Rect> windows = {cv::Rect(300, 200, 40, 40)};
  const Frame next = r.RenderWindows(s2, windows);
  EXPECT_NE(next.bgr.data, kept.bgr.data);
  EXPECT_EQ(cv::norm(kept.bgr, copy, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(kept.bgr, fresh.Render(s1).bgr, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace sb::camera
