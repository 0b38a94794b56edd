sb_add_benchmark(vision_bench
  SOURCES vision_bench.cc ${PROJECT_SOURCE_DIR}/tests/vision/synthetic.cc
  LIBS sb::vision)
