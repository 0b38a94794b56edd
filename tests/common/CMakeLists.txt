sb_add_test(common_test SOURCES angle_test.cc world_state_test.cc rng_test.cc pattern_test.cc
            landmarks_test.cc LIBS sb::common LABELS common)
