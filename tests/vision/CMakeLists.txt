add_library(sb_vision_testing STATIC synthetic.cc)
target_link_libraries(sb_vision_testing PUBLIC sb::vision)

sb_add_test(vision_test
  SOURCES calibration_test.cc colors_test.cc ball_detector_test.cc robot_detector_test.cc
          scale_map_test.cc
  LIBS sb::vision sb_vision_testing
  LABELS vision)

# Ground truth from the renderer and the simulator.
if(SB_WITH_OSMESA)
  sb_add_test(vision_render_test
    SOURCES render_truth_test.cc
    LIBS sb::vision sb::camera sb::sim
    LABELS "vision;camera")
endif()

# The CLI end to end (needs the whole soccerbench binary).
if(TARGET soccerbench)
  sb_add_test(vision_cli_test
    SOURCES cli_test.cc
    LIBS sb::io sb_vision_testing nlohmann_json::nlohmann_json OpenCV::imgcodecs OpenCV::videoio
    LABELS vision)
  target_compile_definitions(vision_cli_test PRIVATE SB_SOCCERBENCH="$<TARGET_FILE:soccerbench>")
  add_dependencies(vision_cli_test soccerbench)
endif()
