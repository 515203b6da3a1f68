// One binary for every x86-64 machine: the bedload launcher is built for the
// baseline instruction set, and beside it the engine's time step (the sources of
// step.hpp's stages) is built again for AVX2 (x86-64-v3) and AVX-512 (x86-64-v4)
// as loadable kernels, with the rest of the engine from the portable library. At start-up
// the launcher picks the widest kernel this CPU runs (or the one named by
// BEDLOAD_KERNEL = avx512 | avx2 | baseline) and hands it the command line.
// Every kernel computes the same arithmetic (no contraction into fused
// multiply-adds, the vector loops' reductions in a fixed order), so they give
// the same bits (test Kernels.EveryKernelGivesTheSameBits); the kernel a run
// used is in its provenance ("isa").
#pragma once

#include <optional>

namespace bedload {

// The kernel's exit code, or nullopt when this binary's own code is the one
// to run (the baseline, a build with BEDLOAD_NATIVE, or no kernels built).
// Exits with a message when BEDLOAD_KERNEL names one this CPU or build lacks.
std::optional<int> run_in_kernel(int argc, char** argv);

}  // namespace bedload
