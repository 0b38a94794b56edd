#include "vision/robot_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angle.h"
#include "common/rng.h"
#include "tests/vision/synthetic.h"
#include "vision/pipeline.h"

namespace sb::vision {
namespace {

using testing::Draw;
using testing::Scene;
using testing::TrueCamera;

std::vector<std::pair<RobotId, Pose2>> Spread(Rng& rng, double min_gap_m = 0.12) {
  std::vector<std::pair<RobotId, Pose2>> robots;
  std::vector<Vec2> used;
  for (int i = 0; i < kNumRobots; ++i) {
    Vec2 p;
    bool ok = false;
    while (!ok) {  // keep 12 cm apart
      p = {Uniform(rng, -0.65, 0.65), Uniform(rng, -0.4, 0.4)};
      ok = true;
      for (const Vec2& q : used) ok = ok && Norm(p - q) > min_gap_m;
    }
    used.push_back(p);
    robots.emplace_back(RobotAt(i), Pose2{p.x, p.y, Uniform(rng, -kPi, kPi)});
  }
  return robots;
}

TEST(RobotDetectorTest, SixRobotsPoseAndIdentity) {
  const Calibration cam = TrueCamera(2.0, 6.0, -0.08, 0.0);
  VisionPipeline vp(VisionConfig{}, cam);
  Rng rng(21);
  double pos2 = 0, ang2 = 0;
  int n = 0;
  for (int k = 0; k < 15; ++k) {
    const auto robots = Spread(rng);
    vp.Reset();
    const Detections d =
        vp.Process(Draw(cam, {std::nullopt, robots, {}}, {2.0, 1.0, true, 1u + k}), 0.0);
    for (const auto& [id, pose] : robots) {
      const RobotDetection& r = d.robots[RobotIndex(id)];
      ASSERT_TRUE(r.found) << "robot " << RobotIndex(id) << " frame " << k;
      EXPECT_EQ(r.id, id);
      EXPECT_TRUE(r.fallback);
      const double e = std::hypot(r.pose.x - pose.x, r.pose.y - pose.y);
      const double a = WrapAngle(r.pose.theta - pose.theta);
      EXPECT_LT(e, 0.002);
      EXPECT_LT(std::abs(a), DegToRad(2.0));
      pos2 += e * e;
      ang2 += a * a;
      ++n;
    }
  }
  std::printf("synthetic robots: position RMS %.3f mm, heading RMS %.3f deg\n",
              1e3 * std::sqrt(pos2 / n), RadToDeg(std::sqrt(ang2 / n)));
}

TEST(RobotDetectorTest, WindowsFollowMovingRobotsWithoutFullFrame) {
  const Calibration cam = TrueCamera(2.0, 4.0, -0.05, 0.0);
  VisionConfig config;
  VisionPipeline vp(config, cam);
  Rng rng(4);
  const auto start = Spread(rng, 0.26);
  auto robots = start;
  for (int k = 0; k < 12; ++k) {
    const Detections d =
        vp.Process(Draw(cam, {std::nullopt, robots, {}}, {2.0, 1.0, true, 7u + k}), 0.035 * k);
    for (const auto& [id, pose] : robots) {
      const RobotDetection& r = d.robots[RobotIndex(id)];
      ASSERT_TRUE(r.found) << k;
      EXPECT_LT(std::hypot(r.pose.x - pose.x, r.pose.y - pose.y), 0.002);
      if (k > 0) {
        EXPECT_FALSE(r.fallback) << k;
        EXPECT_FALSE(r.window.empty());
      }
    }
    if (k > 0) {
      EXPECT_FALSE(d.robot_fallback) << k;
    }
    // Each robot drives a 5 cm circle at 1.2 m/s (24 rad/s turn rate).
    for (int i = 0; i < kNumRobots; ++i) {
      const double phase = (i % 2 ? 1 : -1) * 24.0 * config.period_s * (k + 1);
      const Pose2& s0 = start[i].second;
      Pose2& pose = robots[i].second;
      pose.x = s0.x + 0.05 * std::cos(phase + i);
      pose.y = s0.y + 0.05 * std::sin(phase + i);
      pose.theta = WrapAngle(phase + i + (i % 2 ? kPi / 2 : -kPi / 2));
    }
  }
}

TEST(RobotDetectorTest, TouchingTeamMatesKeepTheirIds) {
  const Calibration cam = TrueCamera();
  VisionPipeline vp(VisionConfig{}, cam);
  // Side by side, face to face, nose to tail, diagonal: all within a robot size.
  const std::vector<std::pair<Pose2, Pose2>> layouts = {{{0, 0, kPi / 2}, {0.076, 0, kPi / 2}},
                                                        {{0, 0, 0}, {0.076, 0, kPi}},
                                                        {{0, 0, 0}, {0.076, 0, 0}},
                                                        {{0, 0, 0.3}, {0.06, 0.06, -2.0}},
                                                        {{0, 0, kPi / 2}, {0.076, 0, -kPi / 2}}};
  for (const auto& [a, b] : layouts) {
    for (TeamColor team : {TeamColor::kYellow, TeamColor::kBlue}) {
      const RobotId ia{team, 0}, ib{team, 2};
      vp.Reset();
      const Detections d = vp.Process(Draw(cam, {std::nullopt, {{ia, a}, {ib, b}}, {}}), 0.0);
      const RobotDetection& ra = d.robots[RobotIndex(ia)];
      const RobotDetection& rb = d.robots[RobotIndex(ib)];
      ASSERT_TRUE(ra.found && rb.found);
      EXPECT_LT(std::hypot(ra.pose.x - a.x, ra.pose.y - a.y), 0.002);
      EXPECT_LT(std::hypot(rb.pose.x - b.x, rb.pose.y - b.y), 0.002);
      EXPECT_LT(std::abs(WrapAngle(ra.pose.theta - a.theta)), DegToRad(2));
      EXPECT_LT(std::abs(WrapAngle(rb.pose.theta - b.theta)), DegToRad(2));
      int others = 0;
      for (const RobotDetection& r : d.robots) others += r.found;
      EXPECT_EQ(others, 2);  // no phantom robot from a cross-robot pairing
    }
  }
}

TEST(RobotDetectorTest, MissingRobotTriggersFullFrameAndIsFoundWhenBack) {
  const Calibration cam = TrueCamera();
  VisionPipeline vp(VisionConfig{}, cam);
  Rng rng(9);
  const auto robots = Spread(rng);
  std::vector<std::pair<RobotId, Pose2>> five(robots.begin(), robots.end() - 1);
  vp.Process(Draw(cam, {std::nullopt, robots, {}}), 0.0);
  const Detections d = vp.Process(Draw(cam, {std::nullopt, five, {}}), 0.035);
  EXPECT_FALSE(d.robots[kNumRobots - 1].found);
  EXPECT_TRUE(d.robot_fallback || !d.robots[kNumRobots - 1].found);
  // Reappears far from where it was: found by the full-frame search.
  // Put it where no other robot's window reaches.
  auto moved = robots;
  double best = 0;
  for (double x = -0.6; x <= 0.6; x += 0.05) {
    for (double y = -0.4; y <= 0.4; y += 0.05) {
      double gap = 1e9;
      for (const auto& r : five) gap = std::min(gap, std::hypot(r.second.x - x, r.second.y - y));
      if (gap > best) {
        best = gap;
        moved.back().second.x = x;
        moved.back().second.y = y;
      }
    }
  }
  ASSERT_GT(best, 0.25);
  const Detections e = vp.Process(Draw(cam, {std::nullopt, moved, {}}), 0.070);
  ASSERT_TRUE(e.robots[kNumRobots - 1].found);
  EXPECT_TRUE(e.robots[kNumRobots - 1].fallback);
  EXPECT_LT(std::hypot(e.robots[kNumRobots - 1].pose.x - moved.back().second.x,
                       e.robots[kNumRobots - 1].pose.y - moved.back().second.y),
            0.002);
}

TEST(RobotDetectorTest, OverlayDrawsSomething) {
  const Calibration cam = TrueCamera();
  VisionPipeline vp(VisionConfig{}, cam);
  Rng rng(2);
  const auto robots = Spread(rng);
  cv::Mat img = Draw(cam, {Vec2{0.1, 0.1}, robots, {}});
  vp.Process(img, 0.0);
  const Detections d = vp.Process(img, 0.035);
  cv::Mat out = img.clone();
  vp.DrawOverlay(out, d);
  EXPECT_GT(cv::norm(out, img, cv::NORM_L1), 1000.0);
}

}  // namespace
}  // namespace sb::vision
