// Controller cost per call and time-to-posture statistics (fuzzy vs proportional).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "common/rng.h"
#include "common/stats.h"
#include "controller/kinematic.h"
#include "controller/motion.h"
#include "controller/strategy.h"

namespace sb::controller {
namespace {

std::vector<std::pair<Pose2, Pose2>> RandomPairs(int n) {
  Rng rng(7);
  std::vector<std::pair<Pose2, Pose2>> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    v.push_back({{Uniform(rng, -0.7, 0.7), Uniform(rng, -0.6, 0.6), Uniform(rng, -kPi, kPi)},
                 {Uniform(rng, -0.7, 0.7), Uniform(rng, -0.6, 0.6), Uniform(rng, -kPi, kPi)}});
  }
  return v;
}

void BM_Drive(benchmark::State& state, const std::string& name) {
  const auto c =
      MakeMotionController(ParseChoice<ControllerKind>(name, "controller"), MotionLimits{});
  const auto pairs = RandomPairs(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = pairs[i++ & 1023];
    benchmark::DoNotOptimize(c->Drive(p.first, p.second));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_Drive, fuzzy, std::string("fuzzy"));
BENCHMARK_CAPTURE(BM_Drive, proportional, std::string("proportional"));

void BM_FuzzyEngineBuild(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(MakeMotionController(ControllerKind::kFuzzy, MotionLimits{}));
  }
}
BENCHMARK(BM_FuzzyEngineBuild)->Unit(benchmark::kMicrosecond);

void BM_TeamStrategyUpdate(benchmark::State& state) {
  const TeamStrategy s(StrategyConfig{},
                       std::shared_ptr<const MotionController>(
                           MakeMotionController(ControllerKind::kFuzzy, MotionLimits{})));
  Observation o;
  o.ball = {{0.1, 0.05}, {-0.3, 0.1}, true};
  for (int k = 1; k <= 40; ++k) o.ball_forecast.push_back({0.1 - 0.0105 * k, 0.05 + 0.0035 * k});
  const Pose2 poses[kNumRobots] = {{-0.7, 0, 1.5},   {-0.3, 0.2, 0}, {-0.2, -0.3, 2},
                                   {0.7, 0.05, 1.5}, {0.3, 0.1, 3},  {0.2, -0.2, -2}};
  for (int i = 0; i < kNumRobots; ++i) o.robots[i] = {poses[i], {}, true};
  TeamState st;
  for (auto _ : state) {
    o.time_s += 0.035;
    benchmark::DoNotOptimize(s.Update(o, &st));
  }
}
BENCHMARK(BM_TeamStrategyUpdate);

// 1000 random starts on the kinematic model (eq. 1, 1 ms steps, 35 ms hold); one pass.
void BM_TimeToPosture(benchmark::State& state, const std::string& name) {
  const auto c =
      MakeMotionController(ParseChoice<ControllerKind>(name, "controller"), MotionLimits{});
  const auto starts = RandomStarts(1000, 20261213);
  std::vector<double> times;
  int reached = 0;
  for (auto _ : state) {
    times.clear();
    reached = 0;
    for (const auto& s : starts) {
      const auto r = RunToPosture(*c, s.start, s.target);
      if (r.reached) {
        ++reached;
        times.push_back(r.time_s);
      }
    }
  }
  state.counters["reached"] = reached;
  state.counters["median_s"] = Quantile(times, 0.5);
  state.counters["p90_s"] = Quantile(times, 0.9);
  state.counters["max_s"] = Quantile(times, 1.0);
}
BENCHMARK_CAPTURE(BM_TimeToPosture, fuzzy, std::string("fuzzy"))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TimeToPosture, proportional, std::string("proportional"))
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sb::controller
