add_executable(soccerbench
  main.cc
  cmd_sim.cc
  cmd_render.cc
  cmd_calibrate.cc
  cmd_detect.cc
  cmd_colors.cc
  detect_video.cc
  cmd_match.cc
  cmd_scenario.cc
  cmd_ablate.cc
  cmd_bench.cc
  cmd_tune.cc
  cmd_serve.cc
  controller_args.cc
  pattern_args.cc
)
target_compile_definitions(soccerbench PRIVATE SB_VERSION="${PROJECT_VERSION}")
target_link_libraries(soccerbench PRIVATE sb::match sb::io sb::bench sb::report sb::net sb::codec
  CLI11::CLI11)
