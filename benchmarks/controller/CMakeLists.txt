sb_add_benchmark(controller_bench SOURCES controller_bench.cc LIBS sb::controller)
