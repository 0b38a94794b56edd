sb_add_benchmark(sim_bench SOURCES sim_bench.cc LIBS sb::sim)
