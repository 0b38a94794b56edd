add_library(sb_vision_testing STATIC synthetic.cc)
target_link_libraries(sb_vision_testing PUBLIC sb::vision)

sb_add_test(vision_test
  SOURCES calibration_test.cc colors_test.cc ball_detector_test.cc robot_detector_test.cc
  LIBS sb::vision sb_vision_testing
  LABELS vision)

# Ground truth from the renderer and the simulator (when both are built).
if(TARGET sb_camera AND TARGET sb_sim)
  get_target_property(_sb_cam_type sb_camera TYPE)
  get_target_property(_sb_sim_type sb_sim TYPE)
  if(NOT _sb_cam_type STREQUAL "INTERFACE_LIBRARY" AND NOT _sb_sim_type STREQUAL "INTERFACE_LIBRARY")
    sb_add_test(vision_render_test
      SOURCES render_truth_test.cc
      LIBS sb::vision sb::camera sb::sim
      LABELS vision)
  endif()
endif()

# The vision file readers (match/vision_io.cc) built on their own, so these
# tests need neither the rest of sb::match nor the modules it links.
sb_add_test(vision_io_test
  SOURCES vision_io_test.cc ${PROJECT_SOURCE_DIR}/match/vision_io.cc
          ${PROJECT_SOURCE_DIR}/match/yaml_util.cc
  LIBS sb::vision sb_vision_testing yaml-cpp
  LABELS vision)

# The CLI end to end (needs the whole soccerbench binary).
if(TARGET soccerbench)
  sb_add_test(vision_cli_test
    SOURCES cli_test.cc ${PROJECT_SOURCE_DIR}/match/vision_io.cc
            ${PROJECT_SOURCE_DIR}/match/yaml_util.cc
    LIBS sb::vision sb_vision_testing yaml-cpp nlohmann_json::nlohmann_json OpenCV::imgcodecs
    LABELS vision)
  target_compile_definitions(vision_cli_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>")
  add_dependencies(vision_cli_test soccerbench)
endif()
