sb_add_test(controller_test
  SOURCES arrival_test.cc subcontrollers_test.cc fuzzy_test.cc posture_test.cc strategy_test.cc
  LIBS sb::controller
  LABELS controller)
