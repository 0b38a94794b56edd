// Physics step throughput: 6 robots and a ball in contact-heavy play.
// Target: >= 200 000 ticks/s on one core (a 5-minute match in < 1.5 s).

#include <benchmark/benchmark.h>

#include "sim/demo.h"
#include "sim/sim.h"

namespace sb::sim {
namespace {

// Everyone chases the ball with a random wander; the referee is on, so goals
// and free balls reset the play to kickoff as in a match.
void BM_StepChasePlay(benchmark::State& state) {
  const SimConfig c;
  Sim sim(c);
  DemoDriver driver(c, 1, 0.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.Step(driver.Commands(sim.state())));
  }
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepChasePlay);

// A permanent scrum: all six robots drive straight at the ball (no wander,
// no referee), so they stay piled up against each other and the ball.
void BM_StepScrum(benchmark::State& state) {
  SimConfig c;
  c.referee.enabled = false;
  Sim sim(c);
  DemoDriver driver(c, 1, 0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.Step(driver.Commands(sim.state())));
  }
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepScrum);

// The step alone with fixed commands (robots spinning in place near each other
// and the ball rolling): the Box2D + drive model floor.
void BM_StepFixedCommands(benchmark::State& state) {
  const SimConfig c;
  Sim sim(c);
  std::array<WheelCommand, kNumRobots> cmd{};
  for (int i = 0; i < kNumRobots; ++i) cmd[i] = {1.2, i % 2 ? 0.4 : -0.4};
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.Step(cmd));
  }
  state.counters["ticks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepFixedCommands);

}  // namespace
}  // namespace sb::sim
