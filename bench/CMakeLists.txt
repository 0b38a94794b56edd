# sb::bench: experiments over many matches: the goal-rate bench (shards,
# resume, merge checks), the shooting drill, sweeps, scenario checks,
# statistics, summaries and the progress line.
add_library(sb_bench
  ablate.cc
  bench.cc
  drill.cc
  invariants.cc
  posture.cc
  progress.cc
  scenario_check.cc
  stats.cc
  summary.cc
  sweep.cc
  tune.cc
)
add_library(sb::bench ALIAS sb_bench)
target_link_libraries(sb_bench PUBLIC sb::match sb::io Threads::Threads PRIVATE NLopt::nlopt)
