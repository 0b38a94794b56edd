# Every .cc in this folder belongs to sb::match (config loaders are added by
# the module that owns the config, as <module>_io.cc).
file(GLOB SB_MATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sb_match ${SB_MATCH_SOURCES})
add_library(sb::match ALIAS sb_match)
target_link_libraries(sb_match PUBLIC
  sb::common sb::sim sb::vision sb::predict sb::controller
  yaml-cpp nlohmann_json::nlohmann_json ${OpenCV_LIBS})
if(SB_WITH_OSMESA)
  target_link_libraries(sb_match PUBLIC sb::camera)
  target_compile_definitions(sb_match PUBLIC SB_WITH_OSMESA=1)
endif()
