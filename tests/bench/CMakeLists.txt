# Experiments: statistics, summaries, shards, resume, merge checks, scenario checks.
sb_add_test(bench_test
  SOURCES ablate_test.cc stats_test.cc summary_test.cc bench_test.cc scenario_check_test.cc posture_test.cc tune_test.cc
          invariants_test.cc
  LIBS sb::bench LABELS bench)

add_test(NAME bench.shard_merge.truth
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.sh $<TARGET_FILE:soccerbench> truth 6)
add_test(NAME bench.resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:soccerbench>)
add_test(NAME bench.options
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/options_test.sh $<TARGET_FILE:soccerbench>)
add_test(NAME bench.ablate_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ablate_cli_test.sh $<TARGET_FILE:soccerbench>)
set_tests_properties(bench.shard_merge.truth bench.resume bench.options bench.ablate_cli
                     PROPERTIES LABELS "bench" TIMEOUT 300)
if(SB_WITH_OSMESA)
  add_test(NAME bench.shard_merge.vision
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.sh $<TARGET_FILE:soccerbench> vision 2)
  set_tests_properties(bench.shard_merge.vision PROPERTIES LABELS "bench" TIMEOUT 300)
endif()
