# The soccerbench CLI end to end: outputs, bad input, exit codes.
sb_add_test(tools_cli_test
  SOURCES cli_test.cc
  LIBS nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::core
  LABELS tools)
target_compile_definitions(tools_cli_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>"
                           SB_WITH_OSMESA=$<BOOL:${SB_WITH_OSMESA}>)
add_dependencies(tools_cli_test soccerbench)
