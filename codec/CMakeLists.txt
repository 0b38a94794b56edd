# sb::codec: image and video files. The front end (static, OpenCV core only) loads
# soccerbench-codec.so on first use; only that module links imgcodecs and videoio
# and, through them, ~220 libraries (GDAL, FFmpeg, GStreamer, ...), so a process
# that reads or writes no picture never maps them. The module is built beside
# soccerbench, like soccerbench-scene.
add_library(soccerbench_codec MODULE module.cc)
set_target_properties(soccerbench_codec PROPERTIES
  OUTPUT_NAME soccerbench-codec
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(soccerbench_codec PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(soccerbench_codec PRIVATE OpenCV::core OpenCV::imgcodecs OpenCV::videoio)

add_library(sb_codec codec.cc)
add_library(sb::codec ALIAS sb_codec)
target_include_directories(sb_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_codec PUBLIC OpenCV::core PRIVATE sb::common ${CMAKE_DL_LIBS})
# The build's own module, for programs that do not sit beside it (tests, fuzzers).
target_compile_definitions(sb_codec PRIVATE
  SB_CODEC_MODULE_BUILD_PATH="$<TARGET_FILE:soccerbench_codec>")
add_dependencies(sb_codec soccerbench_codec)
