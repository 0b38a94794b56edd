# The codec front end and its module: images and videos round-trip through
# soccerbench-codec.so; a missing or foreign module is named; a process that
# writes no picture maps none of OpenCV's codec libraries. The test links
# imgcodecs and videoio itself only to check the module's outputs against them.
add_library(codec_foreign_module MODULE foreign_module.cc)
set_target_properties(codec_foreign_module PROPERTIES PREFIX "")
target_include_directories(codec_foreign_module PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(codec_foreign_module PRIVATE OpenCV::core)

sb_add_test(codec_test
  SOURCES codec_test.cc cli_test.cc
  LIBS sb::codec OpenCV::imgcodecs OpenCV::videoio
  LABELS codec)
target_compile_definitions(codec_test PRIVATE
  SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>"
  SB_CODEC_FOREIGN_MODULE="$<TARGET_FILE:codec_foreign_module>")
add_dependencies(codec_test soccerbench codec_foreign_module)
