// Cost per camera frame of the ball predictors (Update + PredictAt at the
// actuation latency), of RollBall through bounces, and of the robot filter.
#include <benchmark/benchmark.h>

#include <vector>

#include "common/rng.h"
#include "vision/predict/ball_filter.h"
#include "vision/predict/robot_filter.h"

namespace sb::predict {
namespace {

constexpr double kT = 0.035;

// A noisy 1 m/s roll with a wall bounce, 60 frames, replayed in a loop.
std::vector<Vec2> Measurements() {
  const PredictorConfig c;
  Rng rng(Derive(9, 9));
  std::vector<Vec2> z;
  const BallState b0{{-0.2, 0.25}, {0.3, 0.954}};
  for (int k = 0; k < 60; ++k) {
    const Vec2 p = RollBall(b0, k * kT, c.field, c.ball).pos;
    const double nx = Gaussian(rng), ny = Gaussian(rng);
    z.push_back({p.x + 0.002 * nx, p.y + 0.002 * ny});
  }
  return z;
}

void UpdatePredict(benchmark::State& state, const char* name) {
  const std::vector<Vec2> z = Measurements();
  auto p = MakeBallPredictor(ParseChoice<PredictorKind>(name, "predictor"), PredictorConfig{});
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : state) {
    if (k == z.size()) {
      k = 0;
      p->Reset();
    }
    p->Update(z[k++], t);
    benchmark::DoNotOptimize(p->PredictAt(t + 0.07));  // capture + 70 ms latency
    t += kT;
  }
}
BENCHMARK_CAPTURE(UpdatePredict, gh, "gh");
BENCHMARK_CAPTURE(UpdatePredict, kalman, "kalman");

void RollOneSecondWithBounces(benchmark::State& state) {
  const PredictorConfig c;
  const BallState b{{0.0, 0.0}, {2.5, 1.9}};  // several wall contacts in 1 s
  for (auto _ : state) benchmark::DoNotOptimize(RollBall(b, 1.0, c.field, c.ball));
}
BENCHMARK(RollOneSecondWithBounces);

void TimeToReach(benchmark::State& state) {
  const PredictorConfig c;
  const BallState b{{0.0, 0.0}, {2.5, 1.9}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(TimeToReachRolling(b, {-0.3, 0.2}, 0.05, c.field, c.ball, 15.0));
  }
}
BENCHMARK(TimeToReach);

void RobotFilterUpdate(benchmark::State& state) {
  RobotFilter f;
  double t = 0.0;
  for (auto _ : state) {
    f.Update(Pose2{0.3 * t, 0.1, 0.5 * t}, t);
    benchmark::DoNotOptimize(f.PredictAt(t + 0.07));
    t += kT;
    if (t > 3.0) {
      t = 0.0;
      f.Reset();
    }
  }
}
BENCHMARK(RobotFilterUpdate);

}  // namespace
}  // namespace sb::predict
