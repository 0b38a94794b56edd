sb_add_test(predict_test
  SOURCES roll_test.cc gh_filter_test.cc accuracy_test.cc robustness_test.cc robot_filter_test.cc
    coasting_test.cc
  LIBS sb::predict
  LABELS predict)
