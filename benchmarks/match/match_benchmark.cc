// Closed-loop cost: a whole match per iteration (truth and vision mode), and
// the bench summary. The real-time factor is reported as a counter.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "bench/summary.h"
#include "match/match.h"

namespace sb::match {
namespace {

void RunOne(benchmark::State& state, Mode mode) {
  MatchOptions o;
  o.mode = mode;
  o.duration_s = static_cast<double>(state.range(0));
  const MatchConfig c = BuildMatchConfig(o);
  double sim_s = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const MatchResult r = RunMatch(c, seed++);
    benchmark::DoNotOptimize(r.final_hash);
    sim_s += o.duration_s;
  }
  state.counters["realtime_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["maxrss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
}

void BM_MatchTruth(benchmark::State& state) { RunOne(state, Mode::kTruth); }
BENCHMARK(BM_MatchTruth)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(3);

#if SB_WITH_OSMESA
void BM_MatchVision(benchmark::State& state) { RunOne(state, Mode::kVision); }
BENCHMARK(BM_MatchVision)->Arg(60)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(3);
#endif

void BM_Summarize(benchmark::State& state) {
  std::vector<MatchResult> rs(static_cast<std::size_t>(state.range(0)));
  for (std::size_t i = 0; i < rs.size(); ++i) {
    rs[i].index = static_cast<std::int64_t>(i);
    rs[i].home.goals = static_cast<int>(i % 5);
    rs[i].away.goals = static_cast<int>(i % 3);
  }
  for (auto _ : state) benchmark::DoNotOptimize(bench::Summarize(rs).difference.mean);
}
BENCHMARK(BM_Summarize)->Arg(1000);

}  // namespace
}  // namespace sb::match
