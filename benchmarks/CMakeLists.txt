# sb_add_benchmark(<name> SOURCES ... LIBS ...): a Google Benchmark program.
function(sb_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

sb_add_module_subdirs(sim camera vision predict controller match)
