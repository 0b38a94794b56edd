// Frames per second of the camera at 640 x 480 for a mid-game scene (six
// moving robots, a rolling ball): bare, each imperfection alone, all defaults.
// The per-frame path is single-threaded (no OpenCV parallel calls, no GL).

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/world_state.h"
#include "sim/camera/renderer.h"

namespace sb::camera {
namespace {

WorldState MidGame() {
  WorldState s;
  const double xs[kNumRobots] = {-0.55, -0.2, 0.15, 0.5, -0.35, 0.3};
  const double ys[kNumRobots] = {0.1, -0.35, 0.4, -0.1, 0.45, -0.45};
  for (int i = 0; i < kNumRobots; ++i) {
    s.robots[i].pose = {xs[i], ys[i], 0.7 * i - 1.5};
    s.robots[i].twist = {0.6 * std::cos(0.7 * i), 0.6 * std::sin(0.7 * i),
                         2.0};  // 0.6 m/s, 2 rad/s
  }
  s.ball.pos = {0.05, 0.12};
  s.ball.vel = {1.5, -0.4};
  return s;
}

enum Variant { kBare, kNoise, kVignetting, kFlicker, kBlur, kDefaults, kDefaultsDistorted };

CameraConfig ConfigFor(Variant v) {
  CameraConfig c;
  const Imperfections defaults = c.imperfections;
  if (v == kDefaults) return c;
  if (v == kDefaultsDistorted) {
    c.model.k1 = -0.2;
    c.model.k2 = 0.03;
    c.model.tilt_deg = 5;
    return c;
  }
  c.imperfections.noise_sigma = v == kNoise ? defaults.noise_sigma : 0;
  c.imperfections.vignetting = v == kVignetting ? defaults.vignetting : 0;
  c.imperfections.flicker = v == kFlicker ? defaults.flicker : 0;
  c.imperfections.exposure_s = v == kBlur ? defaults.exposure_s : 0;
  c.imperfections.drop_rate = 0;
  return c;
}

void BM_Render(benchmark::State& st) {
  const auto v = static_cast<Variant>(st.range(0));
  Renderer r(ConfigFor(v), 1);
  WorldState s = MidGame();
  for (auto _ : st) {
    s.tick += 35;  // a new frame each time: fresh noise window and flicker
    Frame f = r.Render(s);
    benchmark::DoNotOptimize(f.bgr.data);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Render)
    ->ArgName("variant")
    ->Arg(kBare)
    ->Arg(kNoise)
    ->Arg(kVignetting)
    ->Arg(kFlicker)
    ->Arg(kBlur)
    ->Arg(kDefaults)
    ->Arg(kDefaultsDistorted)
    ->Unit(benchmark::kMicrosecond);

// All defaults, windowed as the match loop does while tracking: a ball window
// and one per robot (sizes of the vision's eq. (3) and robot windows at T = 35 ms).
void BM_RenderWindows(benchmark::State& st) {
  Renderer r(ConfigFor(kDefaults), 1);
  WorldState s = MidGame();
  std::vector<cv::Rect> windows;
  auto around = [&](double x, double y, int side) {
    const cv::Point2d p = r.Project({x, y, 0.04});
    windows.emplace_back(static_cast<int>(p.x) - side / 2, static_cast<int>(p.y) - side / 2, side,
                         side);
  };
  around(s.ball.pos.x, s.ball.pos.y, 100);
  for (const RobotState& rs : s.robots) around(rs.pose.x, rs.pose.y, 76);
  double filled = 0;
  for (auto _ : st) {
    s.tick += 35;
    Frame f = r.RenderWindows(s, windows);
    filled = static_cast<double>(f.valid.count()) / (f.valid.cols() * f.valid.rows());
    benchmark::DoNotOptimize(f.bgr.data);
  }
  st.counters["filled"] = filled;
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_RenderWindows)->Unit(benchmark::kMicrosecond);

// Bare frame of an empty pitch: the fixed cost (copy of the cached background).
void BM_RenderEmpty(benchmark::State& st) {
  CameraConfig c = ConfigFor(kBare);
  Renderer r(c, 1);
  WorldState s;
  for (auto& rs : s.robots) rs.active = false;
  s.ball.pos = {2.0, 2.0};  // out of view
  for (auto _ : st) {
    s.tick += 35;
    Frame f = r.Render(s);
    benchmark::DoNotOptimize(f.bgr.data);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_RenderEmpty)->Unit(benchmark::kMicrosecond);

// One-off cost of a Renderer: OSMesa static scene, ray table, gain map, noise bank.
void BM_Construct(benchmark::State& st) {
  const auto v = static_cast<Variant>(st.range(0));
  const CameraConfig c = ConfigFor(v);
  for (auto _ : st) {
    Renderer r(c, 1);
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_Construct)
    ->Arg(kBare)
    ->Arg(kDefaults)
    ->Arg(kDefaultsDistorted)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sb::camera
