// Per-frame cost of the vision pipeline at 640 x 480: with dynamic windows
// (ball + 6 robots found last frame) and with full-frame search every frame.
// Frames: a 16-frame synthetic sequence (moving ball and robots, noise),
// played forwards and backwards so the motion never jumps.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "common/angle.h"
#include "tests/vision/synthetic.h"
#include "vision/pipeline.h"

namespace sb::vision {
namespace {

struct Sequence {
  Calibration cam = testing::TrueCamera(2.0, 4.0, -0.05, 0.0);
  std::vector<cv::Mat> frames;
  Sequence() {
    for (int k = 0; k < 16; ++k) {
      testing::Scene s;
      s.ball = Vec2{-0.4 + 0.05 * k, 0.1 - 0.02 * k};  // 1.4 m/s at T = 35 ms
      for (int i = 0; i < kNumRobots; ++i) {
        const double a = 0.3 * k + i;
        s.robots.emplace_back(RobotAt(i),
                              Pose2{-0.55 + 0.22 * i + 0.03 * std::cos(a),
                                    (i % 2 ? 0.3 : -0.3) + 0.03 * std::sin(a), WrapAngle(a)});
      }
      frames.push_back(testing::Draw(cam, s, {2.0, 1.0, true, 1u + k}));
    }
  }
};

const Sequence& Frames() {
  static const Sequence seq;
  return seq;
}

void Run(benchmark::State& state, bool windows) {
  const Sequence& seq = Frames();
  VisionConfig config;
  config.use_windows = windows;
  VisionPipeline vp(config, seq.cam);
  vp.Process(seq.frames[0], 0.0);
  const std::size_t n = seq.frames.size();
  std::size_t k = 1;
  int found = 0, fallbacks = 0;
  for (auto _ : state) {
    // Ping-pong through the sequence so motion stays continuous.
    const std::size_t i = k % (2 * n - 2);
    const Detections d = vp.Process(seq.frames[i < n ? i : 2 * n - 2 - i], 0.035 * k);
    benchmark::DoNotOptimize(d);
    found += d.ball.found;
    fallbacks += d.ball.fallback || d.robot_fallback;
    ++k;
  }
  state.counters["ball_found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
  state.counters["fallback"] = benchmark::Counter(fallbacks, benchmark::Counter::kAvgIterations);
}

void BM_VisionWindowed(benchmark::State& state) { Run(state, true); }
BENCHMARK(BM_VisionWindowed)->Unit(benchmark::kMicrosecond);

void BM_VisionFullFrame(benchmark::State& state) { Run(state, false); }
BENCHMARK(BM_VisionFullFrame)->Unit(benchmark::kMicrosecond);

void BM_ColorTableBuild(benchmark::State& state) {
  for (auto _ : state) {
    ColorTable t{ColorClasses{}};
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_ColorTableBuild)->Unit(benchmark::kMillisecond);

void BM_CalibrationFit(benchmark::State& state) {
  const Calibration truth = testing::TrueCamera(2.0, 6.0, -0.08, 0.0);
  const std::vector<PointPair> pts = testing::Landmarks(truth, FieldGeometry{});
  const auto model = static_cast<CalibModel>(state.range(0));
  for (auto _ : state) {
    const Calibration c = Calibration::Fit(pts, model, {640, 480});
    benchmark::DoNotOptimize(c);
  }
  state.SetLabel(ChoiceName(model));
}
BENCHMARK(BM_CalibrationFit)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sb::vision
