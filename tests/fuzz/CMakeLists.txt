# Fuzzing (issue 13): the targets' bodies in one library; the kept inputs run in the
# ordinary suite; with SB_FUZZ (clang, the `fuzz` preset) one libFuzzer program
# per target: build/fuzz/tests/fuzz/fuzz_<target> CORPUS_DIR -max_total_time=20.
set(SB_FUZZ_TARGETS scenario camera colors points calibration fll detect jsonl datagram)
add_library(sb_fuzz_targets STATIC targets.cc)
target_include_directories(sb_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_fuzz_targets PUBLIC sb::io sb::bench sb::vision sb::controller sb::net)

sb_add_test(fuzz_regression_test SOURCES regression_test.cc LIBS sb_fuzz_targets LABELS fuzz)

if(SB_FUZZ)
  foreach(t ${SB_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_main.cc)
    target_compile_definitions(fuzz_${t} PRIVATE SB_FUZZ_TARGET="${t}")
    target_link_libraries(fuzz_${t} PRIVATE sb_fuzz_targets)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(fuzz_all)
  foreach(t ${SB_FUZZ_TARGETS})
    add_dependencies(fuzz_all fuzz_${t})
  endforeach()
endif()
