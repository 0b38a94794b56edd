sb_add_benchmark(camera_benchmark
  SOURCES render_benchmark.cc
  LIBS sb::camera)
