sb_add_test(sim_test
  SOURCES
    ball_test.cc
    box2d_timer_test.cc
    containment_test.cc
    determinism_test.cc
    drive_test.cc
    input_test.cc
    referee_test.cc
  LIBS sb::sim box2d::box2d
  LABELS sim)
