add_library(sb_common
  angle.cc
  locations.cc
  pattern.cc
  landmarks.cc
  rng.cc
  stats.cc
  world_state.cc
)
add_library(sb::common ALIAS sb_common)
target_include_directories(sb_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_common PUBLIC Eigen3::Eigen)
# Where helpers and data are (common/locations.h): relative to the executable when
# installed, this source tree's config/ and scenarios/ for a build-tree binary.
set_source_files_properties(locations.cc PROPERTIES COMPILE_DEFINITIONS
  "SB_HELPER_DIR_FROM_BIN=\"${SB_HELPER_DIR_FROM_BIN}\";SB_DATA_DIR_FROM_BIN=\"${SB_DATA_DIR_FROM_BIN}\";SB_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\"")
