add_library(sb_common
  angle.cc
  companion.cc
  pattern.cc
  landmarks.cc
  rng.cc
  stats.cc
  world_state.cc
)
add_library(sb::common ALIAS sb_common)
target_include_directories(sb_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sb_common PUBLIC Eigen3::Eigen)
