# The settled scenes that `bedload bench` times (bench_scene.cpp), part of the
# engine's command line; the Google Benchmark stages only with BEDLOAD_BUILD_BENCH.
add_library(bedload_bench_scene STATIC bench_scene.cpp)
target_include_directories(bedload_bench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedload_bench_scene PUBLIC bedload_engine)
if(BEDLOAD_KERNELS)  # linked into the kernels (engine/CMakeLists.txt)
  set_target_properties(bedload_bench_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(BEDLOAD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # the stages and the core's own limits (bench_limits.cpp) in one binary, for
  # the roofline table (bench/roofline.py)
  add_executable(bench_stages bench_stages.cpp bench_limits.cpp)
  target_link_libraries(bench_stages PRIVATE bedload_bench_scene bedload_engine benchmark::benchmark)
endif()
