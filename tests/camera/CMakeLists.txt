sb_add_test(camera_test
  SOURCES renderer_test.cc projection_test.cc imperfections_test.cc config_test.cc cast_test.cc
    scene_helper_test.cc scene_cache_test.cc
  LIBS sb::camera sb_camera_gl_list OpenCV::imgproc
  LABELS camera)
