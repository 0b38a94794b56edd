sb_add_test(camera_test
  SOURCES renderer_test.cc projection_test.cc imperfections_test.cc config_test.cc
  LIBS sb::camera OpenCV::imgproc
  LABELS camera)
# The YAML loader lives in sb::match; compile just its two files so this test
# does not depend on every other module being built.
sb_add_test(camera_io_test
  SOURCES camera_io_test.cc ${PROJECT_SOURCE_DIR}/match/camera_io.cc
          ${PROJECT_SOURCE_DIR}/match/yaml_util.cc
  LIBS sb::camera yaml-cpp
  LABELS camera)
