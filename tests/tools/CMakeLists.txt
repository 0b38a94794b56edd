# The soccerbench CLI end to end: outputs, bad input, exit codes.
sb_add_test(tools_cli_test
  SOURCES cli_test.cc
  LIBS nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::videoio OpenCV::core
  LABELS tools)
target_compile_definitions(tools_cli_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>"
                           SB_WITH_OSMESA=$<BOOL:${SB_WITH_OSMESA}>)
add_dependencies(tools_cli_test soccerbench)

# Plausibility warnings: a tilted camera warns, --strict exits 3, plausible runs stay clean.
sb_add_test(tools_plausibility_test
  SOURCES plausibility_test.cc
  LIBS nlohmann_json::nlohmann_json
  LABELS tools)
target_compile_definitions(tools_plausibility_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>"
                           SB_WITH_OSMESA=$<BOOL:${SB_WITH_OSMESA}>)
add_dependencies(tools_plausibility_test soccerbench)

# Bad input, everywhere: each case of bad_input.py against the real binary (one
# stderr line naming the file/line/key/option, exit 2, no file left, no hang), and
# the table in docs/RELIABILITY.md checked against the same case list.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME tools.bad_input
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py run
                 $<TARGET_FILE:soccerbench> $<$<NOT:$<BOOL:${SB_WITH_OSMESA}>>:--no-osmesa>)
set_tests_properties(tools.bad_input PROPERTIES LABELS tools TIMEOUT 600)
add_test(NAME tools.bad_input_doc
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py check-doc
                 ${PROJECT_SOURCE_DIR}/docs/RELIABILITY.md)
set_tests_properties(tools.bad_input_doc PROPERTIES LABELS tools)

# Against the renderer's ground truth: detect --video on a recorded match, and a
# calibration from named landmarks on a tilted, distorted frame.
if(SB_WITH_OSMESA)
  sb_add_test(tools_video_test
    SOURCES video_truth_test.cc
    LIBS sb::io nlohmann_json::nlohmann_json OpenCV::videoio
    LABELS tools)
  target_compile_definitions(tools_video_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>")
  add_dependencies(tools_video_test soccerbench)
endif()

# Docs that cannot drift (tools/make_docs.py): the README's generated blocks (the seed-1
# match, the scenario table, the case count) are what this binary gives, a README edited to
# a wrong score is caught, and every option the docs show is in its command's --help. The
# numbers are the release build's with the camera, so only that build checks them.
if(SB_WITH_OSMESA)  # the docs show the camera's commands and options
  add_test(NAME docs.options
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/make_docs.py options
                   $<TARGET_FILE:soccerbench>)
  set_tests_properties(docs.options PROPERTIES LABELS "docs;tools")
endif()
if(SB_WITH_OSMESA AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME docs.check
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/make_docs.py check
                   $<TARGET_FILE:soccerbench>)
  add_test(NAME docs.selftest
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/make_docs.py selftest
                   $<TARGET_FILE:soccerbench>)
  set_tests_properties(docs.check docs.selftest PROPERTIES LABELS docs TIMEOUT 300)
endif()
