// The fast body cast (row spans found by a conservative world-space test,
// per-sample terms computed once) equals the straightforward per-corner cast
// kept in the renderer as the reference (Renderer::UseReferenceCast), byte for
// byte: fast motion (16 time samples), bodies at and beyond the image edge,
// overlapping robots, a ball under a robot, tilted and distorted cameras,
// circle and rotated-rectangle patches, a ball taller than the robots (seen
// obliquely, where its top is hit by rays that pass the robot-top plane far away).

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "common/rng.h"
#include "sim/camera/renderer.h"
#include "tests/camera/test_util.h"

namespace sb::camera {
namespace {

using testing::CleanConfig;

struct Camera {
  std::string name;
  CameraConfig config;
};

std::vector<Camera> Cameras() {
  std::vector<Camera> out;
  out.push_back({"clean", CleanConfig()});
  out.push_back({"defaults", CameraConfig{}});
  CameraConfig blur;  // long exposure: fast bodies hit the 16-sample cap
  blur.imperfections.exposure_s = 0.04;
  out.push_back({"long exposure", blur});
  CameraConfig distorted;  // the benchmark's distorted variant
  distorted.model.k1 = -0.2;
  distorted.model.k2 = 0.03;
  distorted.model.tilt_deg = 5;
  out.push_back({"distorted", distorted});
  CameraConfig mounted;  // config/examples/tilted_camera.yaml, turned
  mounted.model.position = {0.05, -0.35, 2.0};
  mounted.model.tilt_deg = 10;
  mounted.model.roll_deg = 1.5;
  mounted.model.yaw_deg = 30;
  mounted.model.fov_y_deg = 42;
  mounted.model.k1 = -0.08;
  mounted.model.k2 = 0.01;
  out.push_back({"tilted off-centre", mounted});
  CameraConfig side;  // low and steep: tall side faces, rays far from vertical
  side.model.position = {0.3, -1.1, 1.2};
  side.model.tilt_deg = 40;
  side.model.yaw_deg = -15;
  side.model.fov_y_deg = 60;
  side.model.k1 = 0.05;
  side.imperfections.exposure_s = 0.02;
  out.push_back({"steep side view", side});
  CameraConfig shapes;  // circle and rotated rectangle; ball taller than the robots
  for (RobotPattern& p : shapes.patterns) {
    p.robot_height_m = 0.03;
    p.ids[0] = {{ShapeKind::kCircle, 0.02, 0.02, {0.02, 0.015}, 0, "red"},
                {ShapeKind::kRect, 0.015, 0.01, {0.02, -0.02}, 30, "cyan"}};
  }
  shapes.imperfections.exposure_s = 0.02;
  out.push_back({"shapes, low robots", shapes});
  CameraConfig flat = side;  // oblique rays over the ball's top, far above the robots'
  for (RobotPattern& p : flat.patterns) p.robot_height_m = 0.006;
  out.push_back({"flat robots, steep view", flat});
  return out;
}

// Six robots and the ball: spread over and beyond the picture, or clustered
// on one spot (overlaps, ball under a robot); fast and spinning.
WorldState RandomState(Rng& rng, int n) {
  WorldState s;
  s.tick = 35 * n;
  const bool cluster = n % 3 == 1;
  const double cx = Uniform(rng, -0.7, 0.7), cy = Uniform(rng, -0.6, 0.6);
  for (int i = 0; i < kNumRobots; ++i) {
    RobotState& r = s.robots[i];
    r.active = n % 7 != 3 || i % 2 == 0;
    r.pose = cluster ? Pose2{cx + Uniform(rng, -0.06, 0.06), cy + Uniform(rng, -0.06, 0.06),
                             Uniform(rng, -3.2, 3.2)}
                     : Pose2{Uniform(rng, -1.0, 1.0), Uniform(rng, -0.85, 0.85),
                             Uniform(rng, -3.2, 3.2)};
    const double v = n % 4 == 0 ? 0.0 : 3.0;  // some frames with bodies at rest
    r.twist = {Uniform(rng, -v, v), Uniform(rng, -v, v), Uniform(rng, -8 * v, 8 * v)};
  }
  s.ball.pos = cluster ? Vec2{s.robots[0].pose.x, s.robots[0].pose.y}
                       : Vec2{Uniform(rng, -1.0, 1.0), Uniform(rng, -0.85, 0.85)};
  s.ball.vel = {Uniform(rng, -6.0, 6.0), Uniform(rng, -6.0, 6.0)};
  return s;
}

// First differing pixel, for the failure message.
std::string FirstDifference(const cv::Mat& a, const cv::Mat& b) {
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      if (a.at<cv::Vec3b>(v, u) != b.at<cv::Vec3b>(v, u)) {
        return "pixel (" + std::to_string(u) + ", " + std::to_string(v) + ")";
      }
    }
  }
  return "none";
}

TEST(Cast, FastCastEqualsThePerCornerReferenceByteForByte) {
  for (const Camera& cam : Cameras()) {
    const auto scene = BuildStaticScene(cam.config);
    Renderer fast(cam.config, 11, scene), ref(cam.config, 11, scene);
    ref.UseReferenceCast(true);
    Rng rng(Derive(99, cam.name.size()));
    int drawn = 0;
    for (int n = 0; n < 40; ++n) {
      const WorldState s = RandomState(rng, n);
      const Frame a = fast.Render(s), b = ref.Render(s);
      ASSERT_EQ(a.bgr.total(), b.bgr.total());
      ASSERT_EQ(std::memcmp(a.bgr.data, b.bgr.data, a.bgr.total() * 3), 0)
          << cam.name << ", state " << n << ": " << FirstDifference(a.bgr, b.bgr);
      // Bodies were drawn: the frame is not the bare background (flicker aside).
      if (cv::norm(a.bgr, fast.background(), cv::NORM_INF) > 60) ++drawn;
      // Windowed frames go through the same cast.
      const cv::Point2d p = fast.Project({s.robots[0].pose.x, s.robots[0].pose.y, 0.03});
      const std::vector<cv::Rect> windows = {
          cv::Rect(static_cast<int>(p.x) - 20, static_cast<int>(p.y) - 20, 40, 40),
          cv::Rect(300, 220, 30, 30)};
      const Frame wa = fast.RenderWindows(s, windows), wb = ref.RenderWindows(s, windows);
      for (int v = 0; v < wa.bgr.rows; ++v) {
        for (int u = 0; u < wa.bgr.cols; ++u) {
          if (!wa.valid.Covers(u, v)) continue;
          ASSERT_EQ(wa.bgr.at<cv::Vec3b>(v, u), wb.bgr.at<cv::Vec3b>(v, u))
              << cam.name << ", state " << n << ", windowed, pixel " << u << "," << v;
        }
      }
    }
    EXPECT_GT(drawn, 30) << cam.name;
  }
}

}  // namespace
}  // namespace sb::camera
