// Micro-benchmarks of the hot stages (Google Benchmark), on settled scenes.
// Each reports ns per mobile particle (items_per_second is particles/s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>

#include "run/bench_scene.hpp"
#include "physics/body_forces.hpp"
#include "physics/contacts.hpp"
#include "physics/fluid_models/fluid_model.hpp"
#include "physics/fluid_models/momentum_balance.hpp"
#include "physics/integrate.hpp"
#include "physics/neighbors.hpp"
#include "physics/solid_fraction.hpp"
#include "physics/step.hpp"
#include "run/observables.hpp"
#include "setup/manifest.hpp"
#include "setup/scene.hpp"

using namespace bedload;

namespace {

struct Scene {
  Model m;
  State s;
  Recorder r;
};

// one settled scene per sigma, built once (settling is the expensive part):
// settled 1 s at dt = 5e-6 as the whole-run benchmark does (bench_scene.cpp),
// so that the stages time the states it times, then 0.02 s at its dt = 1e-6
// (bench/run_bench.sh), whose model the stages then run with
Scene& settled(double sigma) {
  static std::map<double, std::unique_ptr<Scene>> cache;
  auto& slot = cache[sigma];
  if (!slot) {
    nlohmann::json in = {{"sediment.sigma", sigma},
                         {"flow.shields", 0.083},
                         {"time.dt", 5e-6},
                         {"output.progress", false}};
    const Params ps = params_from_resolved(resolve_manifest(in, "bench"), "bench");
    slot = std::make_unique<Scene>();
    const Model settle = make_model(ps);
    slot->s = make_initial_state(ps, settle.d);
    prepare_state(settle, slot->s);
    for (int i = 0; i < 200000; ++i) step(settle, slot->s);
    in["time.dt"] = 1e-6;
    slot->m = make_model(params_from_resolved(resolve_manifest(in, "bench"), "bench"));
    prepare_state(slot->m, slot->s);
    for (int i = 0; i < 20000; ++i) step(slot->m, slot->s);
    slot->r = make_recorder(slot->m, slot->s);
  }
  return *slot;
}

// times one stage on a copy of the settled scene's state (every stage starts from the same
// state), under the scene's model or a variant of it
template <class F>
void run_stage_under(benchmark::State& st, const Model& m, F stage) {
  State s = settled(st.range(0) / 10.0).s;
  for (auto _ : st) {
    stage(m, s);
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations() * s.peb.n);
  st.counters["ns_per_particle"] = benchmark::Counter(
      double(st.iterations()) * s.peb.n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
template <class F>
void run_stage(benchmark::State& st, F stage) {
  run_stage_under(st, settled(st.range(0) / 10.0).m, stage);
}

void BM_FullStep(benchmark::State& st) {
  run_stage(st, [](const Model& m, State& s) { step(m, s); });
}
void BM_NeighborBuild(benchmark::State& st) {
  run_stage(st, [](const Model& m, State& s) { build_neighbors(m.p, s); });
}
void BM_NearLists(benchmark::State& st) {
  run_stage(st, [](const Model& m, State& s) { build_near_lists(m.p, s); });
}
// the scene's contact counts per pebble (what bench/roofline.py multiplies
// each contact's work by), as counters of the stage
void count_contacts(benchmark::State& st) {
  const Scene& sc = settled(st.range(0) / 10.0);
  const nlohmann::json counts = pair_counts(sc.m, sc.s);
  for (auto it = counts.begin(); it != counts.end(); ++it)
    st.counters[it.key() + "_per_particle"] = it->get<double>();
  st.counters["state_bytes_per_particle"] = state_bytes(sc.s) / std::max(1, sc.s.peb.n);
  st.counters["pebbles"] = sc.s.peb.n;
}
void BM_PairForces(benchmark::State& st) {
  run_stage(st, pair_forces);
  count_contacts(st);
}
void BM_BedrockForces(benchmark::State& st) { run_stage(st, bedrock_forces); }
void BM_FluidAndPlane(benchmark::State& st) { run_stage(st, body_forces); }
// the two-region rule's exact update of phi and its mask (whole runs skip most)
void BM_SolidFraction(benchmark::State& st) {
  Model two_region = settled(st.range(0) / 10.0).m;
  two_region.p.fluid_model = find_fluid_model("two_region");
  run_stage_under(st, two_region, compute_solid_fraction);
}
// the momentum balance's share of a step: the drag deposits (every 1e-4 s) and the
// fluid solve with the drag table (every 0.01 s), per step on average
void BM_MomentumBalance(benchmark::State& st) { run_stage(st, couple_fluid); }
void BM_Integration(benchmark::State& st) {
  run_stage(st, [](const Model& m, State& s) {
    kick_drift(m, s);
    final_kick(m, s);
  });
}
void BM_ObservableSample(benchmark::State& st) {
  Scene& sc = settled(st.range(0) / 10.0);
  run_stage(st, [&](const Model& m, State& s) {
    double vmax;
    benchmark::DoNotOptimize(static_cover(m, s, sc.r, &vmax));
  });
}

#define SIGMAS ->Arg(3)->Arg(10)->Arg(20)->Arg(40)->ArgName("sigma_x10")
BENCHMARK(BM_FullStep) SIGMAS;
BENCHMARK(BM_NeighborBuild) SIGMAS;
BENCHMARK(BM_NearLists) SIGMAS;
BENCHMARK(BM_PairForces) SIGMAS;
BENCHMARK(BM_BedrockForces) SIGMAS;
BENCHMARK(BM_FluidAndPlane) SIGMAS;
BENCHMARK(BM_SolidFraction) SIGMAS;
BENCHMARK(BM_MomentumBalance) SIGMAS;
BENCHMARK(BM_Integration) SIGMAS;
BENCHMARK(BM_ObservableSample) SIGMAS;

}  // namespace

BENCHMARK_MAIN();
