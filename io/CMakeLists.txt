# sb::io: YAML <-> config structs for every module (camera, colours,
# calibration, points, match options, scenarios) and the JSON match records,
# with file:line errors; atomic output files. The modules themselves read no files.
add_library(sb_io
  ablation_io.cc
  build_info.cc
  camera_io.cc
  controller_io.cc
  files.cc
  pattern_io.cc
  image_header.cc
  record.cc
  rules_io.cc
  scenario_io.cc
  vision_io.cc
  yaml_util.cc
)
add_library(sb::io ALIAS sb_io)
target_link_libraries(sb_io PUBLIC sb::match sb::vision yaml-cpp nlohmann_json::nlohmann_json
  OpenCV::core PRIVATE sb::codec)
target_compile_definitions(sb_io PRIVATE SB_VERSION="${PROJECT_VERSION}")
target_link_libraries(sb_io PUBLIC sb::camera_config)
# The build fingerprint of every record (io/build_info.h): library versions from their
# headers where they have one, commit, flags and the rest from cmake/BuildInfo.cmake.
include(${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake)
sb_build_info(sb_io)
target_include_directories(sb_io PRIVATE ${Protobuf_INCLUDE_DIRS} ${FUZZYLITE_INCLUDE_DIRS})
