// Project() against an independent pinhole + radial (k1, k2) computation, and
// the rendered ball under tilt and distortion at the analytic pixel.

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "sim/camera/renderer.h"
#include "tests/camera/test_util.h"

namespace sb::camera {
namespace {

using testing::BallOnly;
using testing::CleanConfig;
using testing::FindBlob;
using testing::IsOrange;

// Written out from the documented model, independently of the library:
// camera axes in world: base x_c = +x, y_c = -y, z_c = -z; then roll about the
// optical axis, tilt about world x, yaw about world z.
cv::Point2d Expected(const CameraModel& m, const Vec3& w) {
  const double t = DegToRad(m.tilt_deg), ro = DegToRad(m.roll_deg), ya = DegToRad(m.yaw_deg);
  // Camera axes after roll (in the base camera frame expressed in world axes).
  const double bx[3] = {std::cos(ro), -std::sin(ro), 0};   // R0 * (cos, sin, 0)
  const double by[3] = {-std::sin(ro), -std::cos(ro), 0};  // R0 * (-sin, cos, 0)
  const double bz[3] = {0, 0, -1};
  auto tilt_yaw = [&](const double a[3], double out[3]) {
    const double x = a[0], y = std::cos(t) * a[1] - std::sin(t) * a[2],
                 z = std::sin(t) * a[1] + std::cos(t) * a[2];
    out[0] = std::cos(ya) * x - std::sin(ya) * y;
    out[1] = std::sin(ya) * x + std::cos(ya) * y;
    out[2] = z;
  };
  double ax[3], ay[3], az[3];
  tilt_yaw(bx, ax);
  tilt_yaw(by, ay);
  tilt_yaw(bz, az);
  const double d[3] = {w.x - m.position.x, w.y - m.position.y, w.z - m.position.z};
  const double xc = d[0] * ax[0] + d[1] * ax[1] + d[2] * ax[2];
  const double yc = d[0] * ay[0] + d[1] * ay[1] + d[2] * ay[2];
  const double zc = d[0] * az[0] + d[1] * az[1] + d[2] * az[2];
  const double x = xc / zc, y = yc / zc, r2 = x * x + y * y;
  const double k = 1 + m.k1 * r2 + m.k2 * r2 * r2;
  const double f = 0.5 * m.height_px / std::tan(0.5 * DegToRad(m.fov_y_deg));
  return {f * x * k + (m.width_px - 1) / 2.0, f * y * k + (m.height_px - 1) / 2.0};
}

TEST(Projection, MatchesIndependentPinholeWithDistortion) {
  CameraConfig c = CleanConfig();
  for (const auto& [tilt, roll, yaw, k1, k2] :
       {std::tuple{0.0, 0.0, 0.0, 0.0, 0.0}, std::tuple{12.0, 0.0, 0.0, 0.0, 0.0},
        std::tuple{0.0, 0.0, 0.0, -0.2, 0.05}, std::tuple{-9.0, 4.0, 7.0, -0.15, 0.02},
        std::tuple{5.0, -3.0, 180.0, 0.1, 0.0}}) {
    c.model.tilt_deg = tilt;
    c.model.roll_deg = roll;
    c.model.yaw_deg = yaw;
    c.model.k1 = k1;
    c.model.k2 = k2;
    c.model.position = {0.02, -0.03, 2.1};
    for (double x = -0.8; x <= 0.8; x += 0.2) {
      for (double y = -0.6; y <= 0.6; y += 0.2) {
        for (double z : {0.0, 0.075}) {
          const cv::Point2d want = Expected(c.model, {x, y, z});
          const cv::Point2d got = ProjectPoint(c.model, {x, y, z});
          EXPECT_NEAR(got.x, want.x, 1e-9);
          EXPECT_NEAR(got.y, want.y, 1e-9);
        }
      }
    }
  }
}

TEST(Projection, OverheadCameraMapsWorldAxesToImageAxes) {
  const CameraModel m;
  const cv::Point2d c = ProjectPoint(m, {0, 0, 0});
  EXPECT_NEAR(c.x, 319.5, 1e-12);
  EXPECT_NEAR(c.y, 239.5, 1e-12);
  EXPECT_GT(ProjectPoint(m, {0.5, 0, 0}).x, c.x);  // +x right
  EXPECT_LT(ProjectPoint(m, {0, 0.5, 0}).y, c.y);  // +y up
  // Positive tilt looks towards +y: the centre spot moves down the image.
  CameraModel t = m;
  t.tilt_deg = 10;
  EXPECT_GT(ProjectPoint(t, {0, 0, 0}).y, c.y + 50);
}

TEST(Projection, DefaultViewFitsFieldGoalsAndWallsWithMargin) {
  const CameraConfig c;
  const FieldGeometry& f = c.field;
  const double xo = f.HalfLength() + f.goal_depth_m + f.wall_thickness_m;
  const double yo = f.HalfWidth() + f.wall_thickness_m;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const cv::Point2d p = ProjectPoint(c.model, {sx * xo, sy * yo, f.wall_height_m});
      EXPECT_GT(p.x, 5);
      EXPECT_LT(p.x, 634);
      EXPECT_GT(p.y, 5);
      EXPECT_LT(p.y, 474);
    }
  }
}

TEST(Projection, BehindTheCameraThrows) {
  EXPECT_THROW(ProjectPoint(CameraModel{}, {0, 0, 3.0}), std::invalid_argument);
}

TEST(Projection, RenderedBallFollowsTiltAndDistortionExactly) {
  CameraConfig c = CleanConfig();
  c.model.tilt_deg = 8;
  c.model.roll_deg = -2;
  c.model.k1 = -0.22;
  c.model.k2 = 0.05;
  Renderer r(c, 3);
  const double rad = c.ball.radius_m;
  for (const Vec2 p : {Vec2{0.0, 0.0}, Vec2{0.6, 0.45}, Vec2{-0.68, -0.3}, Vec2{0.4, -0.35}}) {
    const Frame f = r.Render(BallOnly(p.x, p.y));
    const testing::Blob b = FindBlob(f.bgr, IsOrange);
    const cv::Point2d want = Expected(c.model, {p.x, p.y, rad});
    ASSERT_GT(b.count, 40) << p.x << "," << p.y;
    EXPECT_NEAR(b.centroid.x, want.x, 0.5) << p.x << "," << p.y;
    EXPECT_NEAR(b.centroid.y, want.y, 0.5) << p.x << "," << p.y;
    // And the distortion really moved it: the undistorted pinhole is elsewhere.
    CameraModel pin = c.model;
    pin.k1 = pin.k2 = 0;
    if (std::hypot(p.x, p.y) > 0.3) {
      EXPECT_GT(cv::norm(Expected(pin, {p.x, p.y, rad}) - want), 3.0);
    }
  }
}

}  // namespace
}  // namespace sb::camera
