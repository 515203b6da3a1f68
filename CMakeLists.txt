cmake_minimum_required(VERSION 3.25)
project(bedload VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the engine's speed is part of its contract.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)
# No -ffast-math: results must not depend on the compiler's reassociation.
# -fno-math-errno drops the errno branch around sqrt, -fno-trapping-math lets
# selects of computed values vectorise; neither changes a result (tested).
add_compile_options(-fno-math-errno -fno-trapping-math)
# '#pragma omp simd' only (order-free reductions such as a max); no threads.
add_compile_options(-fopenmp-simd)
# No contraction into fused multiply-adds: a*b + c rounds twice, as written,
# on every instruction set, so a build with AVX-512 gives the same numbers as
# a baseline x86-64 build (the determinism test checks a fingerprint).
add_compile_options(-ffp-contract=off)
# Instruction sets. The hot loops are written to vectorise and the widest
# vectors pay (about 25 % at sigma = 4), but a binary built for this machine
# (BEDLOAD_NATIVE) stops on an older one. By default the build is portable:
# everything for x86-64-v2, and on x86-64 the engine again as kernels for AVX2
# (x86-64-v3) and AVX-512 (x86-64-v4) that the bedload launcher picks from at
# start-up (engine/cli/kernel_dispatch.hpp). The tests and tools link the portable
# engine; every kernel gives the same bits (no contraction, above).
option(BEDLOAD_NATIVE "Compile everything for this machine's instruction set (-march=native), no kernels" OFF)
if(BEDLOAD_NATIVE)
  add_compile_options(-march=native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v2)
endif()
if(NOT BEDLOAD_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT BEDLOAD_SANITIZE AND NOT BEDLOAD_FUZZ)
  set(kernels_default ON)
else()
  set(kernels_default OFF)
endif()
option(BEDLOAD_KERNELS "Build the AVX2 and AVX-512 kernels the launcher loads" ${kernels_default})
set(BEDLOAD_KERNEL_NAMES avx2 avx512)
set(BEDLOAD_KERNEL_ARCHS x86-64-v3 x86-64-v4)

# The sanitizer build (make test-sanitize): AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal; with BEDLOAD_FUZZ (clang) the
# libraries also carry libFuzzer's coverage instrumentation.
option(BEDLOAD_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(BEDLOAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(BEDLOAD_FUZZ "Build the libFuzzer target (clang only)" OFF)
if(BEDLOAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BEDLOAD_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++, or run make test-sanitize")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-Wno-pass-failed)  # sanitizers keep some 'omp simd' loops scalar: expected, not a problem
endif()

option(BEDLOAD_BUILD_TESTS "Build the CTest suite" ON)
option(BEDLOAD_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GSL REQUIRED)

# version and git describe, refreshed at every build
add_custom_target(bedload_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/version.hpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.hpp ${CMAKE_BINARY_DIR}/generated/fingerprints.hpp)

add_subdirectory(engine)
add_subdirectory(analysis)

if(BEDLOAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# the settled scenes of `bedload bench` always; the micro-benchmarks with BEDLOAD_BUILD_BENCH
add_subdirectory(bench)
