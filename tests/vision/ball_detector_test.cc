#include "vision/ball_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "common/angle.h"
#include "common/rng.h"
#include "tests/vision/synthetic.h"
#include "vision/pipeline.h"

namespace sb::vision {
namespace {

using testing::Draw;
using testing::Look;
using testing::Scene;
using testing::TrueCamera;

class BallDetectorTest : public ::testing::Test {
 protected:
  BallDetectorTest() : cam_(TrueCamera(2.0, 6.0, -0.08, 0.0)) {}

  // Pixel error of a detection against the exact projection of the ball centre.
  double PxError(const BallDetection& d, Vec2 ball) const {
    const cv::Point2d truth = cam_.WorldToImage({ball.x, ball.y, BallParams{}.radius_m});
    return cv::norm(d.px - truth);
  }

  Calibration cam_;
  VisionConfig config_;
};

TEST_F(BallDetectorTest, WindowSideIsEquationThree) {
  const BallDetector det(config_, cam_);
  const cv::Point2d c = cam_.WorldToImage({0, 0, config_.ball.radius_m});
  // Local scale from two exact projections 1 cm apart.
  const cv::Point2d a = cam_.WorldToImage({0.01, 0, config_.ball.radius_m});
  const cv::Point2d b = cam_.WorldToImage({0, 0.01, config_.ball.radius_m});
  const double s = 0.5 * (cv::norm(a - c) + cv::norm(b - c)) / 0.01;
  const double want =
      2 * config_.ball.radius_m * s + 2 * config_.ball_vmax_mps * s * config_.period_s;
  EXPECT_NEAR(det.WindowSidePx(c), want, 0.05 * want);  // scale sampled on a coarse grid
  EXPECT_NEAR(det.WindowAt(c).width, want, 2.0);
}

TEST_F(BallDetectorTest, SubPixelCentroidAllOverThePitch) {
  VisionPipeline vp(config_, cam_);
  Rng rng(5);
  double worst = 0, sum2 = 0;
  int n = 0;
  for (int i = 0; i < 60; ++i) {
    const Vec2 ball{Uniform(rng, -0.7, 0.7), Uniform(rng, -0.6, 0.6)};
    const cv::Point2d q = cam_.WorldToImage({ball.x, ball.y, config_.ball.radius_m});
    if (!cv::Rect(10, 10, 620, 460).contains(q)) continue;  // tilted view: not all visible
    vp.Reset();
    const Detections d = vp.Process(Draw(cam_, {ball, {}, {}}, {2.0, 1.0, true, 1u + i}), 0.0);
    ASSERT_TRUE(d.ball.found) << "ball at " << ball.x << "," << ball.y;
    EXPECT_TRUE(d.ball.fallback);  // no previous position: full frame
    const double e = PxError(d.ball, ball);
    worst = std::max(worst, e);
    sum2 += e * e;
    ++n;
    const Vec2 w = d.ball.world;
    EXPECT_LT(Norm(w - ball), 0.002);
  }
  std::printf("synthetic ball centroid: RMS %.3f px, worst %.3f px\n", std::sqrt(sum2 / n), worst);
  EXPECT_GT(n, 40);
  EXPECT_LT(worst, 0.5);
}

TEST_F(BallDetectorTest, DynamicWindowTracksBallAtVmax) {
  VisionPipeline vp(config_, cam_);
  // Along a diagonal at exactly v_max, each frame T later, with the blur of a
  // 10 ms exposure.
  const double step = config_.ball_vmax_mps * config_.period_s;
  const Vec2 dir{std::sqrt(0.5), std::sqrt(0.5)};
  Vec2 ball{-0.55, -0.45};
  int frames = 0;
  for (int k = 0; k < 10; ++k, ball = ball + step * dir) {
    Scene s{ball, {}, config_.ball_vmax_mps * 0.010 * dir};
    const Detections d = vp.Process(Draw(cam_, s, {2.0, 1.0, true, 9u + k}), k * 0.035);
    ASSERT_TRUE(d.ball.found) << "frame " << k;
    EXPECT_LT(PxError(d.ball, ball), 0.7) << "frame " << k;
    if (k > 0) {
      EXPECT_FALSE(d.ball.fallback) << "frame " << k;
      EXPECT_TRUE(d.ball.window.contains(cv::Point(d.ball.px)));
      EXPECT_LT(d.ball.window.area(), 640 * 480 / 10);
    }
    ++frames;
  }
  EXPECT_EQ(frames, 10);
}

TEST_F(BallDetectorTest, FasterThanVmaxFallsBackAndReacquiresInTheSameFrame) {
  VisionPipeline vp(config_, cam_);
  Vec2 ball{-0.3, 0.0};
  ASSERT_TRUE(vp.Process(Draw(cam_, {ball, {}, {}}), 0.0).ball.found);
  // 2.5 v_max for one period: outside the eq. (3) window.
  ball = ball + Vec2{2.5 * config_.ball_vmax_mps * config_.period_s, 0};
  const Detections d = vp.Process(Draw(cam_, {ball, {}, {}}), 0.035);
  EXPECT_TRUE(d.ball.fallback);
  ASSERT_TRUE(d.ball.found);
  EXPECT_FALSE(d.ball.dynamic_window.contains(cv::Point(d.ball.px)));
  EXPECT_LT(PxError(d.ball, ball), 0.5);
  // Next frame: back to the window.
  const Detections e = vp.Process(Draw(cam_, {ball, {}, {}}), 0.070);
  EXPECT_TRUE(e.ball.found);
  EXPECT_FALSE(e.ball.fallback);
}

TEST_F(BallDetectorTest, PredictedPixelCentresTheWindow) {
  VisionPipeline vp(config_, cam_);
  const Vec2 ball{0.2, 0.1};
  const cv::Point2d pred = cam_.WorldToImage({0.22, 0.1, config_.ball.radius_m});
  const Detections d = vp.Process(Draw(cam_, {ball, {}, {}}), 0.0, pred);
  ASSERT_TRUE(d.ball.found);
  EXPECT_FALSE(d.ball.fallback);
  const cv::Point2d mid = 0.5 * cv::Point2d(d.ball.window.tl() + d.ball.window.br());
  EXPECT_LT(cv::norm(mid - pred), 1.5);
}

TEST_F(BallDetectorTest, PredictionFarOffTheImageSearchesTheWholeFrame) {
  // A diverging predictor can ask for a window at 1e300 px or NaN: no window (the
  // cast to int would be undefined), and the full-frame search still finds the ball.
  const BallDetector det(config_, cam_);
  const double nan = std::nan("");
  for (const cv::Point2d far : {cv::Point2d(1e300, -1e300), cv::Point2d(-3e9, 240),
                                cv::Point2d(nan, 100), cv::Point2d(320, nan)}) {
    EXPECT_TRUE(det.WindowAt(far).empty()) << far;
    VisionPipeline vp(config_, cam_);
    const Vec2 ball{0.1, -0.2};
    const Detections d = vp.Process(Draw(cam_, {ball, {}, {}}), 0.0, far);
    ASSERT_TRUE(d.ball.found) << far;
    EXPECT_TRUE(d.ball.fallback);
    EXPECT_LT(PxError(d.ball, ball), 0.5);
  }
  // A window that overlaps the image only in part is clipped to it.
  const cv::Rect edge = det.WindowAt({-5.0, 100.0});
  EXPECT_EQ(edge.x, 0);
  EXPECT_GT(edge.width, 0);
  EXPECT_LT(edge.width, det.WindowSidePx({-5.0, 100.0}));
}

TEST_F(BallDetectorTest, NoPhantomBallFromNoiseFlickerOrPatches) {
  VisionPipeline vp(config_, cam_);
  std::vector<std::pair<RobotId, Pose2>> robots;
  for (int i = 0; i < kNumRobots; ++i) {
    robots.emplace_back(RobotAt(i), Pose2{-0.5 + 0.2 * i, 0.1 * (i % 3) - 0.1, 0.7 * i});
  }
  for (int k = 0; k < 20; ++k) {
    const double gain = 1.0 + 0.15 * std::sin(k);  // strong flicker
    const Detections d =
        vp.Process(Draw(cam_, {std::nullopt, robots, {}}, {6.0, gain, true, 100u + k}), k * 0.035);
    EXPECT_FALSE(d.ball.found) << "phantom ball at " << d.ball.px << " frame " << k;
    EXPECT_TRUE(d.ball.fallback);
  }
}

TEST_F(BallDetectorTest, BallTouchingARobotIsFoundOnce) {
  VisionPipeline vp(config_, cam_);
  const RobotParams robot;
  for (double theta : {0.0, kPi / 2, kPi, 1.0}) {
    const Pose2 pose{0.3, -0.2, theta};
    // Ball touching the robot's front face, beside the red ID patch.
    const double reach = 0.5 * robot.size_m + BallParams{}.radius_m + 0.001;
    const Vec2 ball{pose.x + reach * std::cos(theta), pose.y + reach * std::sin(theta)};
    vp.Reset();
    const Detections d =
        vp.Process(Draw(cam_, {ball, {{RobotId{TeamColor::kYellow, 0}, pose}}, {}}, {2.0}), 0.0);
    ASSERT_TRUE(d.ball.found) << theta;
    EXPECT_LT(Norm(d.ball.world - ball), 0.002) << theta;
    EXPECT_TRUE(d.robots[0].found);
  }
}

TEST_F(BallDetectorTest, RejectsRegionsThatAreNotABall) {
  VisionPipeline vp(config_, cam_);
  // A big orange square (5x the ball area) and a thin orange stripe.
  cv::Mat img = Draw(cam_, {});
  cv::rectangle(img, cv::Rect(100, 100, 35, 35), cv::Scalar(0, 120, 255), -1);
  cv::rectangle(img, cv::Rect(300, 300, 60, 3), cv::Scalar(0, 120, 255), -1);
  cv::rectangle(img, cv::Rect(500, 50, 3, 3), cv::Scalar(0, 120, 255), -1);
  const Detections d = vp.Process(img, 0.0);
  EXPECT_FALSE(d.ball.found) << d.ball.px;
}

}  // namespace
}  // namespace sb::vision
