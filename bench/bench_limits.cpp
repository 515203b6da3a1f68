// What this core can do at best, measured in the same run as the stages
// (linked into bench_stages; make bench interleaves the repetitions of both
// at random, so that a slow spell of a shared core hits both alike;
// bench/roofline.py divides each stage's work by these rates):
//   clock     a chain of dependent integer adds, one cycle each
//   stream    a[i] = b[i] + s c[i] over arrays that fit L1, L2, L3 or only DRAM
//   flops     independent vector multiply-adds (no FMA: the engine has none)
//   sqrt, div vector square roots and divisions, independent
//   scatter   x[idx[k]] += v[k], random indices into an L1-resident array
//             (the flush's add of each contact's results to its two pebbles)
//   gather    sum of x[idx[k]], the same indices (the scans' loads of each
//             partner's position and velocity)
// Compiled like the bench build (-march=native), so the vectors are this
// CPU's widest. Every loop's result is kept (DoNotOptimize) so nothing is
// folded away.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

// 100 dependent adds per iteration: 100 cycles on any x86-64 core since the
// Pentium 4's double-pumped ALU (latency 1).
void BM_Clock(benchmark::State& st) {
  std::uint64_t x = 0;
  for (auto _ : st) {
#if defined(__x86_64__)
#define BEDLOAD_ADD10                                                      \
  "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t" \
  "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
    asm volatile(BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10
                     BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10 BEDLOAD_ADD10
                 : "+r"(x));
#undef BEDLOAD_ADD10
#else
    for (int k = 0; k < 100; ++k) benchmark::DoNotOptimize(x += 1);
#endif
  }
  benchmark::DoNotOptimize(x);
  st.counters["cycles_per_s"] =
      benchmark::Counter(100.0 * st.iterations(), benchmark::Counter::kIsRate);
}

// stream triad; range(0) = the three arrays' bytes together, in KiB
void BM_Stream(benchmark::State& st) {
  const std::size_t n = std::size_t(st.range(0)) * 1024 / (3 * sizeof(double));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 0.5;
  double* __restrict pa = a.data();
  const double* __restrict pb = b.data();
  const double* __restrict pc = c.data();
  for (auto _ : st) {
    for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::DoNotOptimize(pa);
    benchmark::ClobberMemory();
  }
  st.counters["bytes_per_s"] =
      benchmark::Counter(24.0 * n * st.iterations(), benchmark::Counter::kIsRate);
}

// 16 independent accumulators, each x = x * m + a in every lane (2 flops)
void BM_Flops(benchmark::State& st) {
  constexpr int kLanes = 8, kChains = 16;
  alignas(64) double x[kChains][kLanes];
  for (int c = 0; c < kChains; ++c)
    for (int l = 0; l < kLanes; ++l) x[c][l] = 1.0 + 1e-3 * (c + l);
  const double m = 0.999999, a = 1e-6;
  for (auto _ : st) {
    for (int rep = 0; rep < 64; ++rep)
      for (int c = 0; c < kChains; ++c)
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) x[c][l] = x[c][l] * m + a;
    benchmark::DoNotOptimize(x);
  }
  st.counters["flops_per_s"] = benchmark::Counter(2.0 * 64 * kChains * kLanes * st.iterations(),
                                                  benchmark::Counter::kIsRate);
}

// y = op(x) over arrays that stay in L1, vectorised: results per second
template <class Op>
void elementwise_rate(benchmark::State& st, Op op) {
  constexpr int n = 1024;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = 1.0 + i;
  const double* __restrict px = x.data();
  double* __restrict py = y.data();
  for (auto _ : st) {
#pragma omp simd
    for (int i = 0; i < n; ++i) py[i] = op(px[i]);
    benchmark::DoNotOptimize(py);
    benchmark::ClobberMemory();
  }
  st.counters["per_s"] =
      benchmark::Counter(double(n) * st.iterations(), benchmark::Counter::kIsRate);
}
void BM_Sqrt(benchmark::State& st) {
  elementwise_rate(st, [](double x) { return std::sqrt(x); });
}
void BM_Div(benchmark::State& st) {
  elementwise_rate(st, [](double x) { return 3.0 / x; });
}

// x[idx[k]] += v[k] for 4096 random indices into 1024 doubles: each add is a
// load, an add and a store at an address known only at run time
void BM_ScatterAdd(benchmark::State& st) {
  constexpr int n = 1024, m = 4096;
  std::vector<double> x(n, 0.0), v(m, 1e-9);
  std::vector<int> idx(m);
  std::mt19937 rng(1);
  for (int& k : idx) k = static_cast<int>(rng() % n);
  double* __restrict px = x.data();
  const double* __restrict pv = v.data();
  const int* __restrict pi = idx.data();
  for (auto _ : st) {
    for (int k = 0; k < m; ++k) px[pi[k]] += pv[k];
    benchmark::DoNotOptimize(px);
    benchmark::ClobberMemory();
  }
  st.counters["per_s"] =
      benchmark::Counter(double(m) * st.iterations(), benchmark::Counter::kIsRate);
}

void BM_GatherLoad(benchmark::State& st) {
  constexpr int n = 1024, m = 4096;
  std::vector<double> x(n, 1e-9);
  std::vector<int> idx(m);
  std::mt19937 rng(1);
  for (int& k : idx) k = static_cast<int>(rng() % n);
  const double* __restrict px = x.data();
  const int* __restrict pi = idx.data();
  for (auto _ : st) {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;  // four chains: the adds do not limit it
    for (int k = 0; k < m; k += 4) {
      s0 += px[pi[k]];
      s1 += px[pi[k + 1]];
      s2 += px[pi[k + 2]];
      s3 += px[pi[k + 3]];
    }
    benchmark::DoNotOptimize(s0 + s1 + s2 + s3);
  }
  st.counters["per_s"] =
      benchmark::Counter(double(m) * st.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Clock);
// 24 KiB (L1), 384 KiB (L2), 8 MiB (L3 on most server parts), 768 MiB (DRAM)
BENCHMARK(BM_Stream)->ArgName("KiB")->Arg(24)->Arg(384)->Arg(8192)->Arg(786432);
BENCHMARK(BM_Flops);
BENCHMARK(BM_Sqrt);
BENCHMARK(BM_Div);
BENCHMARK(BM_ScatterAdd);
BENCHMARK(BM_GatherLoad);
