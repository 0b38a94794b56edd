// Accuracy of both ball predictors on analytic trajectories + σ = 2 mm noise.
// The Kalman filter is held to the figures; the paper's g-h filter is
// printed beside it and held to looser bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "common/rng.h"
#include "tests/predict/truth.h"
#include "vision/predict/ball_filter.h"

namespace sb::predict {
namespace {

using testing::Max;
using testing::Measure;
using testing::OneBounce;
using testing::Quantile;
using testing::Rms;
using testing::StraightRoll;

constexpr double kT = 0.035;
constexpr double kSigma = 0.002;
constexpr int kSeeds = 30;
constexpr int kWarmup = 10;  // frames before errors count (filter converging)

using Truth = std::function<BallState(double)>;

struct Errors {
  std::vector<double> one_step;  // |PredictAt(t_k + T) - truth| after frame k
  std::vector<double> half_s;    // |PredictAt(t_k + 0.5 s) - truth|
  std::vector<double> stop;      // |PredictAt(t_k + 20 s) - stop point|
};

// Feeds kSeeds noisy copies of `truth` (frames k = 0..frames-1) and collects errors
// from frame kWarmup on. Horizons beyond `valid_until` are skipped.
Errors RunFilter(const std::string& name, const Truth& truth, int frames, double valid_until,
                 std::optional<Vec2> stop_point, std::uint64_t stream) {
  Errors e;
  const PredictorConfig config;
  for (int seed = 0; seed < kSeeds; ++seed) {
    Rng rng(Derive(stream, static_cast<std::uint64_t>(seed)));
    const std::vector<Vec2> z = Measure(truth, frames, kT, kSigma, rng);
    auto p = MakeBallPredictor(ParseChoice<PredictorKind>(name, "predictor"), config);
    for (int k = 0; k < frames; ++k) {
      const double t = k * kT;
      p->Update(z[k], t);
      if (k < kWarmup) continue;
      if (t + kT <= valid_until)
        e.one_step.push_back(Norm(p->PredictAt(t + kT).pos - truth(t + kT).pos));
      if (t + 0.5 <= valid_until)
        e.half_s.push_back(Norm(p->PredictAt(t + 0.5).pos - truth(t + 0.5).pos));
      if (stop_point) e.stop.push_back(Norm(p->PredictAt(t + 20.0).pos - *stop_point));
    }
  }
  return e;
}

void Print(const char* scenario, const std::string& name, const Errors& e) {
  std::printf("[%s %-6s] one-step RMS %.2f mm | 0.5 s RMS %.2f mm max %.2f mm", scenario,
              name.c_str(), 1e3 * Rms(e.one_step), 1e3 * Rms(e.half_s), 1e3 * Max(e.half_s));
  if (!e.stop.empty()) std::printf(" | stop point max %.2f mm", 1e3 * Max(e.stop));
  std::printf("\n");
}

const BallParams kBall;

TEST(PredictorAccuracy, StraightRollAtOneMetrePerSecond) {
  const Vec2 p0{-0.6, -0.25}, v0{0.995, 0.0998};  // |v0| = 1 m/s
  const Truth truth = [&](double t) { return StraightRoll(p0, v0, kBall.rolling_decel_mps2, t); };
  // 1.2 s of roll: 0.98 m, nowhere near a wall.
  const Errors kf = RunFilter("kalman", truth, 35, 1.2, std::nullopt, 11);
  const Errors gh = RunFilter("gh", truth, 35, 1.2, std::nullopt, 11);
  Print("straight", "kalman", kf);
  Print("straight", "gh", gh);
  EXPECT_LE(Rms(kf.one_step), 0.003);
  EXPECT_LE(Rms(kf.half_s), 0.015);
  EXPECT_LE(Rms(gh.one_step), 0.006);
  EXPECT_LE(Rms(gh.half_s), 0.060);
}

TEST(PredictorAccuracy, PredictedStopPoint) {
  const Vec2 p0{-0.5, 0.1}, v0{0.8, 0.0};
  const Vec2 stop{-0.5 + 0.8 * 0.8 / (2 * kBall.rolling_decel_mps2), 0.1};  // x = 0.567
  const Truth truth = [&](double t) { return StraightRoll(p0, v0, kBall.rolling_decel_mps2, t); };
  // 3.5 s of frames; the ball stops at 2.67 s. The stop point is asked from every frame
  // after the warm-up (the ball still at 0.7 m/s): its error is v·δv/a, so it shrinks
  // as the ball slows.
  constexpr int kFrames = 100;
  const Errors kf = RunFilter("kalman", truth, kFrames, 3.5, stop, 12);
  const Errors gh = RunFilter("gh", truth, kFrames, 3.5, stop, 12);
  auto final_errors = [](const Errors& e) {  // the last frame of every seed (ball at rest)
    std::vector<double> out;
    for (std::size_t i = kFrames - kWarmup - 1; i < e.stop.size(); i += kFrames - kWarmup) {
      out.push_back(e.stop[i]);
    }
    return out;
  };
  std::printf("[stop     kalman] stop point error RMS %.2f mm p95 %.2f mm, at rest max %.2f mm\n",
              1e3 * Rms(kf.stop), 1e3 * Quantile(kf.stop, 0.95), 1e3 * Max(final_errors(kf)));
  std::printf("[stop     gh    ] stop point error RMS %.2f mm p95 %.2f mm, at rest max %.2f mm\n",
              1e3 * Rms(gh.stop), 1e3 * Quantile(gh.stop, 0.95), 1e3 * Max(final_errors(gh)));
  EXPECT_LE(Rms(kf.stop), 0.020);
  EXPECT_LE(Quantile(kf.stop, 0.95), 0.020);
  EXPECT_LE(Max(final_errors(kf)), 0.020);
  EXPECT_LE(Rms(gh.stop), 0.060);  // textbook g-h: lags the deceleration, see the notes
  EXPECT_LE(Max(final_errors(gh)), 0.020);
}

TEST(PredictorAccuracy, WallBounce) {
  const FieldGeometry field;
  const Vec2 p0{-0.2, 0.25}, v0{0.3, 0.954};  // 1 m/s, meets the top wall at ~0.42 s
  const double wall_y = field.HalfWidth() - kBall.radius_m;
  const Truth truth = [&](double t) {
    return OneBounce(p0, v0, kBall.rolling_decel_mps2, kBall.wall_restitution, wall_y, t);
  };
  const Errors kf = RunFilter("kalman", truth, 40, 1.4, std::nullopt, 13);
  const Errors gh = RunFilter("gh", truth, 40, 1.4, std::nullopt, 13);
  Print("bounce", "kalman", kf);
  Print("bounce", "gh", gh);
  EXPECT_LE(Rms(kf.one_step), 0.003);
  EXPECT_LE(Rms(kf.half_s), 0.030);
  EXPECT_LE(Rms(gh.one_step), 0.025);  // textbook g-h knows no walls
}

TEST(PredictorAccuracy, BallAtRest) {
  const Vec2 p0{0.3, -0.2};
  const Truth truth = [&](double) { return BallState{p0, {0, 0}}; };
  const Errors kf = RunFilter("kalman", truth, 60, 10.0, p0, 14);
  const Errors gh = RunFilter("gh", truth, 60, 10.0, p0, 14);
  Print("rest", "kalman", kf);
  Print("rest", "gh", gh);
  EXPECT_LE(Rms(kf.one_step), 0.003);
  EXPECT_LE(Rms(kf.half_s), 0.003);
  EXPECT_LE(Max(kf.stop), 0.010);
  EXPECT_LE(Rms(gh.one_step), 0.004);
  EXPECT_LE(Max(gh.stop), 0.015);
}

}  // namespace
}  // namespace sb::predict
