# Google Benchmark of the pair loop (the same code as `sphconv bench`).
if(benchmark_FOUND)
  add_executable(pair_loop_benchmark pair_loop_benchmark.cpp)
  target_link_libraries(pair_loop_benchmark PRIVATE sphconv_harness benchmark::benchmark)
endif()
