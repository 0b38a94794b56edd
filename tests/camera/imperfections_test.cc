// Noise, vignetting, flicker, motion blur and dropped frames: each seeded,
// each doing what it says.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/camera/renderer.h"
#include "tests/camera/test_util.h"

namespace sb::camera {
namespace {

using testing::BallOnly;
using testing::CleanConfig;
using testing::FindBlob;
using testing::IsOrange;

WorldState Busy(std::int64_t tick) {
  WorldState s;
  s.tick = tick;
  for (int i = 0; i < kNumRobots; ++i) {
    s.robots[i].pose = {-0.5 + 0.2 * i, i % 2 ? 0.3 : -0.3, 0.4 * i};
    s.robots[i].twist = {0.4, -0.2, 1.5};
  }
  s.ball.pos = {0.1, 0.05};
  s.ball.vel = {1.5, 0.5};
  return s;
}

TEST(Imperfections, SameSeedSameBytesDifferentSeedDifferentNoise) {
  const CameraConfig c;  // all default imperfections
  Renderer a(c, 42), b(c, 42), other(c, 43);
  const Frame fa = a.Render(Busy(350));
  const Frame fb = b.Render(Busy(350));
  ASSERT_EQ(fa.bgr.total(), fb.bgr.total());
  EXPECT_EQ(std::memcmp(fa.bgr.data, fb.bgr.data, fa.bgr.total() * 3), 0);
  // Rendering other frames first does not change a frame (seed + tick only).
  a.Render(Busy(35));
  const Frame again = a.Render(Busy(350));
  EXPECT_EQ(std::memcmp(fa.bgr.data, again.bgr.data, fa.bgr.total() * 3), 0);
  const Frame fo = other.Render(Busy(350));
  EXPECT_GT(cv::norm(fa.bgr, fo.bgr, cv::NORM_L1), 1e5);
  // The next frame of the same renderer has fresh noise too.
  EXPECT_GT(cv::norm(fa.bgr, a.Render(Busy(385)).bgr, cv::NORM_L1), 1e5);
}

TEST(Imperfections, NoiseIsZeroMeanGaussianWithTheConfiguredSigma) {
  CameraConfig c = CleanConfig();
  c.imperfections.noise_sigma = 4.0;
  Renderer r(c, 7);
  const cv::Mat& bg = r.background();
  double sum = 0, sum2 = 0, n = 0;
  for (std::int64_t tick : {0, 35, 70}) {
    WorldState s = BallOnly(0.3, 0.3);  // on black floor: excluded below
    s.tick = tick;
    const Frame f = r.Render(s);
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const int b = bg.at<cv::Vec3b>(v, u)[1];
        if (b < 30 || b > 225) continue;  // away from clipping
        const double d = f.bgr.at<cv::Vec3b>(v, u)[1] - b;
        sum += d;
        sum2 += d * d;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 10000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.15);
  EXPECT_NEAR(sd, std::sqrt(16.0 + 1.0 / 12.0), 0.15);  // plus rounding to integers
}

TEST(Imperfections, VignettingDarkensTheCorners) {
  CameraConfig c = CleanConfig();
  const cv::Mat flat = Renderer(c, 1).background().clone();
  c.imperfections.vignetting = 0.3;
  Renderer r(c, 1);
  const cv::Mat& vig = r.background();
  // Corner (surround grey): gain 1 - 0.3; top middle: 1 - 0.3 * rho^2.
  const double corner = vig.at<cv::Vec3b>(0, 0)[1], corner0 = flat.at<cv::Vec3b>(0, 0)[1];
  ASSERT_GT(corner0, 50);
  EXPECT_NEAR(corner / corner0, 0.7, 0.02);
  const double mid = vig.at<cv::Vec3b>(2, 320)[1], mid0 = flat.at<cv::Vec3b>(2, 320)[1];
  EXPECT_GT(mid / mid0, corner / corner0 + 0.1);
  EXPECT_LT(mid / mid0, 1.0);
  // Bodies are darkened too: the same ball is dimmer near a corner.
  const Frame f = r.Render(BallOnly(0.68, 0.58));
  const Frame f0 = Renderer(CleanConfig(), 1).Render(BallOnly(0.68, 0.58));
  double s = 0, s0 = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (IsOrange(f0.bgr.at<cv::Vec3b>(v, u))) {
        s += f.bgr.at<cv::Vec3b>(v, u)[2];
        s0 += f0.bgr.at<cv::Vec3b>(v, u)[2];
      }
    }
  }
  EXPECT_LT(s, 0.9 * s0);
}

TEST(Imperfections, FlickerScalesTheWholeFrame) {
  CameraConfig c = CleanConfig();
  c.imperfections.flicker = 0.05;
  Renderer r(c, 5);
  const cv::Mat& bg = r.background();
  double sum = 0, sum2 = 0;
  const int frames = 60;
  for (int k = 0; k < frames; ++k) {
    WorldState s = BallOnly(0, 0);
    s.tick = 35 * k;
    const Frame f = r.Render(s);
    const double g = cv::mean(f.bgr.row(1))[1] / cv::mean(bg.row(1))[1];
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / frames, sd = std::sqrt(sum2 / frames - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(sd, 0.05, 0.02);
}

// Red-channel moments of the ball (it sits on black floor, nothing else is red).
struct Moments {
  double mass = 0, mu = 0, mv = 0, var_u = 0, var_v = 0;
};

Moments BallMoments(const cv::Mat& bgr) {
  Moments m;
  double su = 0, sv = 0, suu = 0, svv = 0;
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(v, u);
      if (p[2] < 3 || p[0] > 0.3 * p[2] + 2) continue;
      const double w = p[2];
      m.mass += w;
      su += w * u;
      sv += w * v;
      suu += w * u * u;
      svv += w * v * v;
    }
  }
  m.mu = su / m.mass;
  m.mv = sv / m.mass;
  m.var_u = suu / m.mass - m.mu * m.mu;
  m.var_v = svv / m.mass - m.mv * m.mv;
  return m;
}

TEST(Imperfections, MotionBlurSmearsAFastBallOverSeveralPixels) {
  CameraConfig c = CleanConfig();
  c.imperfections.exposure_s = 0.010;
  Renderer r(c, 1);
  const double rad = c.ball.radius_m;
  WorldState still = BallOnly(0.1, 0.1);
  WorldState fast = still;
  fast.ball.vel = {2.0, 0.0};  // 2 cm during the exposure
  const double smear_px = r.Project({0.11, 0.1, rad}).x - r.Project({0.09, 0.1, rad}).x;
  EXPECT_GT(smear_px, 6.0);
  const Moments ms = BallMoments(r.Render(still).bgr);
  const Moments mf = BallMoments(r.Render(fast).bgr);
  // A box blur of length L adds L^2 / 12 to the variance along the motion only.
  EXPECT_NEAR(mf.var_u - ms.var_u, smear_px * smear_px / 12.0, 0.2 * smear_px * smear_px / 12.0);
  EXPECT_NEAR(mf.var_v, ms.var_v, 0.3);
  EXPECT_NEAR(mf.mass, ms.mass, 0.02 * ms.mass);  // light is spread, not lost
  const testing::Blob bs = FindBlob(r.Render(still).bgr, IsOrange);
  const testing::Blob bf = FindBlob(r.Render(fast).bgr, IsOrange);
  EXPECT_GE(bf.box.width - bs.box.width, 3);
  // Exposure centred on the capture tick: the smear is centred on the ball.
  EXPECT_NEAR(mf.mu, ms.mu, 0.2);
  EXPECT_NEAR(mf.mv, ms.mv, 0.2);
  const cv::Point2d want = r.Project({0.1, 0.1, rad});
  EXPECT_NEAR(bf.centroid.x, want.x, 0.5);
  EXPECT_NEAR(bf.centroid.y, want.y, 0.5);
  // No exposure, no smear.
  c.imperfections.exposure_s = 0;
  Renderer sharp(c, 1);
  EXPECT_NEAR(BallMoments(sharp.Render(fast).bgr).var_u, ms.var_u, 0.05);
}

TEST(Imperfections, DroppedFramesAreSeededAndEmpty) {
  CameraConfig c = CleanConfig();
  c.imperfections.drop_rate = 0.3;
  Renderer r(c, 11), same(c, 11);
  int dropped = 0;
  for (int k = 0; k < 300; ++k) {
    WorldState s = BallOnly(0, 0);
    s.tick = 35 * k;
    const Frame f = r.Render(s);
    EXPECT_EQ(f.capture_tick, s.tick);
    EXPECT_EQ(f.dropped, same.Render(s).dropped);
    if (f.dropped) {
      ++dropped;
      EXPECT_TRUE(f.bgr.empty());
    } else {
      EXPECT_FALSE(f.bgr.empty());
    }
  }
  EXPECT_GT(dropped, 60);  // 90 expected, sd ~8
  EXPECT_LT(dropped, 120);
}

}  // namespace
}  // namespace sb::camera
