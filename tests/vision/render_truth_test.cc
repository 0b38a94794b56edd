// Ground-truth tests against the camera renderer: a simulated match (seeded
// chase-the-ball driver) rendered every T = 35 ms with the default
// imperfections, processed by the vision pipeline under each calibration
// model fitted from the renderer's own calibration targets.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/angle.h"
#include "sim/camera/renderer.h"
#include "sim/demo.h"
#include "sim/sim.h"
#include "vision/pipeline.h"

namespace sb::vision {
namespace {

constexpr int kPeriodTicks = 35;

std::vector<PointPair> Targets(const camera::Renderer& r) {
  std::vector<PointPair> pts;
  for (const camera::CalibrationPoint& c : camera::CalibrationTargets(r)) {
    pts.push_back({c.u, c.v, c.x, c.y, c.z});
  }
  return pts;
}

// True when the segment from the camera to p passes through a robot body.
bool Occluded(const Vec3& cam, const Vec3& p, const WorldState& s, double size) {
  for (const RobotState& r : s.robots) {
    if (!r.active) continue;
    const double c = std::cos(-r.pose.theta), sn = std::sin(-r.pose.theta);
    auto local = [&](const Vec3& w) {
      const double dx = w.x - r.pose.x, dy = w.y - r.pose.y;
      return Vec3{c * dx - sn * dy, sn * dx + c * dy, w.z};
    };
    const Vec3 a = local(cam), b = local(p);
    const double lo[3] = {-0.5 * size, -0.5 * size, 0}, hi[3] = {0.5 * size, 0.5 * size, size};
    const double o[3] = {a.x, a.y, a.z}, d[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
    double t0 = 0, t1 = 1;
    bool hit = true;
    for (int k = 0; k < 3 && hit; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        hit = o[k] >= lo[k] && o[k] <= hi[k];
        continue;
      }
      double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      hit = t0 <= t1;
    }
    if (hit && t1 < 1.0 - 1e-9) return true;
  }
  return false;
}

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0 : std::sqrt(s / static_cast<double>(v.size()));
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

struct Stats {
  std::string name;
  double fit_rms_mm = 0;
  std::vector<double> ball_err_mm;
  int ball_visible = 0, ball_found = 0, phantoms = 0, fallbacks = 0, ball_hidden = 0, frames = 0;
  std::vector<double> robot_err_mm, heading_err_deg;
  int robot_expected = 0, robot_found = 0, swaps = 0, gross = 0;
  std::vector<double> ms;  // Process wall time per frame (information only)
  void Print() const {
    std::printf(
        "%-10s fit %.3f mm | ball RMS %.2f mm p99 %.2f mm found %.2f%% (%d/%d visible, %d hidden, "
        "%d frames) off>20mm %d fallback frames %d | robots RMS %.2f mm heading RMS %.2f deg found "
        "%.2f%% swaps %d "
        "off>37mm %d | median %.3f ms/frame\n",
        name.c_str(), fit_rms_mm, Rms(ball_err_mm), Percentile(ball_err_mm, 0.99),
        100.0 * ball_found / std::max(1, ball_visible), ball_found, ball_visible, ball_hidden,
        frames, phantoms, fallbacks, Rms(robot_err_mm), Rms(heading_err_deg),
        100.0 * robot_found / std::max(1, robot_expected), swaps, gross, Percentile(ms, 0.5));
  }
};

// Runs `seconds` of a seeded match through each calibration model.
std::vector<Stats> RunMatch(const camera::CameraConfig& cc, double seconds, std::uint64_t seed) {
  camera::Renderer renderer(cc, seed);
  const std::vector<PointPair> pts = Targets(renderer);
  const cv::Size size(cc.model.width_px, cc.model.height_px);
  std::vector<Stats> stats;
  std::vector<std::unique_ptr<VisionPipeline>> pipes;
  VisionConfig vc;
  vc.exposure_s = std::max(cc.imperfections.exposure_s, 1e-3);
  for (CalibModel m : {CalibModel::kCamera, CalibModel::kHomography, CalibModel::kBilinear}) {
    const Calibration cal = Calibration::Fit(pts, m, size);
    pipes.push_back(std::make_unique<VisionPipeline>(vc, cal));
    Stats s;
    s.name = ChoiceName(m);
    s.fit_rms_mm = cal.rms_mm();
    stats.push_back(s);
  }
  sim::SimConfig sc;
  sim::Sim sim(sc);
  sim.SetState(sim::KickoffState(sc, TeamColor::kYellow, true));
  sim::DemoDriver driver(sc, seed + 1, 0.3);
  const int frames = static_cast<int>(seconds * 1000.0 / kPeriodTicks);
  const double margin = 8;
  for (int f = 0; f < frames; ++f) {
    for (int t = 0; t < kPeriodTicks; ++t) sim.Step(driver.Commands(sim.state()));
    const WorldState& w = sim.state();
    const camera::Frame frame = renderer.Render(w);
    if (frame.dropped) continue;
    const Vec3 ball{w.ball.pos.x, w.ball.pos.y, sc.ball.radius_m};
    const cv::Point2d bpx = renderer.Project(ball);
    const bool in_image = bpx.x >= margin && bpx.y >= margin && bpx.x <= size.width - 1 - margin &&
                          bpx.y <= size.height - 1 - margin;
    const bool hidden = Occluded(cc.model.position, ball, w, sc.robot.size_m);
    const bool ball_visible = in_image && !hidden;
    for (std::size_t p = 0; p < pipes.size(); ++p) {
      Stats& s = stats[p];
      ++s.frames;
      s.ball_hidden += in_image && hidden;
      const Detections d = pipes[p]->Process(frame.bgr, TickToSeconds(w.tick));
      s.fallbacks += d.ball.fallback;
      s.ms.push_back(d.elapsed_ms);
      if (d.ball.found) {
        const double e = 1e3 * Norm(d.ball.world - w.ball.pos);
        if (e > 20.0) {
          ++s.phantoms;  // a detection nowhere near the ball
        } else if (ball_visible) {
          s.ball_err_mm.push_back(e);
        }
      }
      if (ball_visible) {
        ++s.ball_visible;
        s.ball_found += d.ball.found && 1e3 * Norm(d.ball.world - w.ball.pos) <= 20.0;
      }
      for (int i = 0; i < kNumRobots; ++i) {
        const RobotState& r = w.robots[i];
        if (!r.active) continue;
        const cv::Point2d rpx = renderer.Project({r.pose.x, r.pose.y, sc.robot.size_m});
        if (!cv::Rect(15, 15, size.width - 30, size.height - 30).contains(rpx)) continue;
        ++s.robot_expected;
        const RobotDetection& rd = d.robots[i];
        if (!rd.found) continue;
        ++s.robot_found;
        const double e = std::hypot(rd.pose.x - r.pose.x, rd.pose.y - r.pose.y);
        // A swap: reported nearer another robot's true place than its own.
        for (int j = 0; j < kNumRobots; ++j) {
          if (j != i && w.robots[j].active &&
              std::hypot(rd.pose.x - w.robots[j].pose.x, rd.pose.y - w.robots[j].pose.y) < e) {
            ++s.swaps;
            break;
          }
        }
        if (e > 0.5 * sc.robot.size_m) {
          ++s.gross;
          continue;
        }
        s.robot_err_mm.push_back(1e3 * e);
        s.heading_err_deg.push_back(RadToDeg(WrapAngle(rd.pose.theta - r.pose.theta)));
      }
    }
  }
  for (const Stats& s : stats) s.Print();
  return stats;
}

void ExpectCameraModelTargets(const Stats& cam) {
  EXPECT_LE(Rms(cam.ball_err_mm), 2.0);
  EXPECT_LE(Percentile(cam.ball_err_mm, 0.99), 6.0);
  EXPECT_GE(cam.ball_found, 0.995 * cam.ball_visible);
  EXPECT_EQ(cam.phantoms, 0);
  EXPECT_LE(Rms(cam.robot_err_mm), 3.0);
  EXPECT_LE(Rms(cam.heading_err_deg), 2.0);
  EXPECT_EQ(cam.swaps, 0);
  EXPECT_EQ(cam.gross, 0);
  EXPECT_GE(cam.robot_found, 0.99 * cam.robot_expected);
}

TEST(RenderTruthTest, SixtySecondMatchDefaultCamera) {
  const camera::CameraConfig cc;  // default imperfections: noise, vignetting, flicker, blur
  const std::vector<Stats> s = RunMatch(cc, 60.0, 42);
  ASSERT_EQ(s.size(), 3u);
  ASSERT_GE(s[0].ball_visible, 1000);  // the rest: centre hidden behind a robot or out of view
  ExpectCameraModelTargets(s[0]);
  // The floor maps see the ball and the robot tops with parallax.
  EXPECT_GT(Rms(s[2].robot_err_mm), Rms(s[0].robot_err_mm));
}

TEST(RenderTruthTest, TiltedDistortedCamera) {
  camera::CameraConfig cc;
  cc.model.tilt_deg = 5.0;
  cc.model.k1 = -0.08;
  cc.model.fov_y_deg = 44.0;
  const std::vector<Stats> s = RunMatch(cc, 20.0, 7);
  ASSERT_EQ(s.size(), 3u);
  ASSERT_GE(s[0].ball_visible, 300);
  ExpectCameraModelTargets(s[0]);
  EXPECT_GT(s[2].fit_rms_mm, s[0].fit_rms_mm + 0.5);  // bilinear cannot model tilt + lens
  EXPECT_GT(Rms(s[2].ball_err_mm), 2.0 * Rms(s[0].ball_err_mm));
}

// Harsher imperfections than the defaults: triple noise, 10 % flicker, more
// vignetting. No detection may land away from the ball (no phantom balls),
// and the ball is still found.
TEST(RenderTruthTest, NoPhantomsUnderStrongNoiseAndFlicker) {
  camera::CameraConfig cc;
  cc.imperfections.noise_sigma = 6.0;
  cc.imperfections.flicker = 0.10;
  cc.imperfections.vignetting = 0.35;
  const std::vector<Stats> s = RunMatch(cc, 8.0, 11);
  ASSERT_GE(s[0].ball_visible, 100);
  EXPECT_EQ(s[0].phantoms, 0);
  EXPECT_GE(s[0].ball_found, 0.99 * s[0].ball_visible);
  EXPECT_LE(Rms(s[0].ball_err_mm), 3.0);
  EXPECT_EQ(s[0].swaps, 0);
}

// Rendered ball (with its motion blur) rolling at v_max: every frame is found
// inside the eq. (3) window; a jump beyond the window (a kick between frames)
// falls back to the full frame and is found in that same frame.
TEST(RenderTruthTest, DynamicWindowAtVmaxAndFallbackBeyondIt) {
  const camera::CameraConfig cc;
  camera::Renderer renderer(cc, 3);
  const Calibration cal = Calibration::Fit(Targets(renderer), CalibModel::kCamera, {640, 480});
  VisionConfig vc;
  VisionPipeline vp(vc, cal);
  WorldState w;
  for (int i = 0; i < kNumRobots; ++i) {
    w.robots[i].pose = {-0.6 + 0.24 * i, -0.45, 0.0};
  }
  const Vec2 vel{vc.ball_vmax_mps * 0.8, vc.ball_vmax_mps * 0.6};  // |v| = v_max
  w.ball = {{-0.55, -0.35}, vel};
  for (int k = 0; k < 8; ++k) {
    w.tick = k * kPeriodTicks;
    const Detections d = vp.Process(renderer.Render(w).bgr, TickToSeconds(w.tick));
    ASSERT_TRUE(d.ball.found) << k;
    EXPECT_LT(Norm(d.ball.world - w.ball.pos), 0.003) << k;
    if (k > 0) {
      EXPECT_FALSE(d.ball.fallback) << k;
    }
    w.ball.pos = w.ball.pos + vc.period_s * vel;
  }
  // Teleport 0.3 m (more than the half-window r + v_max T = 0.16 m).
  w.ball.pos = w.ball.pos + Vec2{0.3, -0.1};
  w.tick += kPeriodTicks;
  const Detections d = vp.Process(renderer.Render(w).bgr, TickToSeconds(w.tick));
  EXPECT_TRUE(d.ball.fallback);
  ASSERT_TRUE(d.ball.found);
  EXPECT_LT(Norm(d.ball.world - w.ball.pos), 0.003);
  w.tick += kPeriodTicks;
  w.ball.pos = w.ball.pos + vc.period_s * vel;
  const Detections e = vp.Process(renderer.Render(w).bgr, TickToSeconds(w.tick));
  EXPECT_TRUE(e.ball.found);
  EXPECT_FALSE(e.ball.fallback);
}

}  // namespace
}  // namespace sb::vision
