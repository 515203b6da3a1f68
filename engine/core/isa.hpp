// The instruction set this build was compiled for (BEDLOAD_NATIVE compiles for
// the build machine), recorded in every output, and a check at start-up that
// the CPU running it has it: a binary built on an AVX-512 node then stops
// with a message on an older one instead of an illegal instruction mid-run.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace bedload {

inline const char* compiled_isa() {
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
  return "avx512";
#elif defined(__AVX2__) && defined(__FMA__)
  return "avx2";
#else
  return "baseline";
#endif
}

// Whether this CPU runs a kernel's instruction set: "avx512" (x86-64-v4), "avx2"
// (x86-64-v3) or "baseline" (what every x86-64 runs).
inline bool cpu_runs(const char* isa) {
  const std::string k = isa;
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (k == "avx512")
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
           __builtin_cpu_supports("avx512cd") && cpu_runs("avx2");
  if (k == "avx2")
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
           __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
#endif
  return k == "baseline";
}

// Exits with a message when this CPU lacks what the build uses.
inline void require_compiled_isa() {
  if (!cpu_runs(compiled_isa())) {
    std::fprintf(
        stderr,
        "bedload: this binary was built for %s (BEDLOAD_NATIVE on another machine) and this CPU "
        "lacks it; "
        "rebuild here (make build) or configure with -DBEDLOAD_NATIVE=OFF for a portable build\n",
        compiled_isa());
    std::exit(1);
  }
}

}  // namespace bedload
