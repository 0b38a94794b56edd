sb_add_benchmark(match_benchmark SOURCES match_benchmark.cc LIBS sb::match sb::bench)
