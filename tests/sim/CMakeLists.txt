sb_add_test(sim_test
  SOURCES
    ball_test.cc
    containment_test.cc
    determinism_test.cc
    drive_test.cc
    input_test.cc
    referee_test.cc
  LIBS sb::sim
  LABELS sim)
