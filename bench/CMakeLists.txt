# The Google Benchmark stages (only with BEDLOAD_BUILD_BENCH); the settled scenes that
# `bedload bench` times live in the engine (engine/run/bench_scene.cpp).
if(BEDLOAD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # the stages and the core's own limits (bench_limits.cpp) in one binary, for
  # the roofline table (bench/roofline.py)
  add_executable(bench_stages bench_stages.cpp bench_limits.cpp)
  target_link_libraries(bench_stages PRIVATE bedload_engine benchmark::benchmark)
endif()
