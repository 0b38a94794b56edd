# The closed loop only: options, the loop, latency queue, observers, metrics.
# Files, experiments and pictures live in io/, bench/ and report/.
add_library(sb_match
  assets.cc
  match.cc
  metrics.cc
  options.cc
  result.cc
  scenario.cc
)
add_library(sb::match ALIAS sb_match)
target_link_libraries(sb_match PUBLIC
  sb::common sb::sim sb::camera_config sb::vision sb::predict sb::controller OpenCV::imgproc)
if(SB_WITH_OSMESA)
  target_link_libraries(sb_match PUBLIC sb::camera)
  target_compile_definitions(sb_match PUBLIC SB_WITH_OSMESA=1)
endif()
