#!/bin/sh
# bench/roofline.py on made-up stage timings and core limits with round
# numbers: each ceiling must come out as the work counted in the script
# divided by its rate, the binding one the largest, and measured / limit the
# ratio to it. Prints PASS, or what differs.
#   tests/roofline_arithmetic.sh SOURCE_DIR
set -eu
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python3 - "$src" "$dir" <<'PY'
import sys
import json, subprocess, sys
src, d = sys.argv[1], sys.argv[2]
def bm(name, **counters):
    return dict(name=name + "_median", run_name=name, aggregate_name="median", **counters)
counts = dict(near_per_particle=2.0, within_reach_per_particle=1.0, evaluated_per_particle=1.0,
              bed_near_per_particle=0.0, bed_within_reach_per_particle=0.0, bed_evaluated_per_particle=0.0,
              plane_near_per_particle=0.0, plane_kept_per_particle=0.0, touching_per_particle=1.0,
              list_per_particle=3.0, state_bytes_per_particle=100.0, pebbles=10)  # 1000 bytes: in L1
stages = {"context": {"host_name": "test"}, "benchmarks": [
    bm("BM_FullStep/sigma_x10:10", ns_per_particle=40e-9),
    bm("BM_Integration/sigma_x10:10", ns_per_particle=4e-9),
    bm("BM_FluidAndPlane/sigma_x10:10", ns_per_particle=3e-9),
    bm("BM_PairForces/sigma_x10:10", ns_per_particle=10e-9, **counts),
    bm("BM_BedrockForces/sigma_x10:10", ns_per_particle=1e-9)]}
limits = {"benchmarks": [
    bm("BM_Clock", cycles_per_s=3e9), bm("BM_Flops", flops_per_s=28e9), bm("BM_Sqrt", per_s=2e9),
    bm("BM_Div", per_s=4e9), bm("BM_ScatterAdd", per_s=12e9), bm("BM_GatherLoad", per_s=14e9),
    bm("BM_Stream/KiB:24", bytes_per_s=462e9), bm("BM_Stream/KiB:384", bytes_per_s=100e9),
    bm("BM_Stream/KiB:8192", bytes_per_s=50e9), bm("BM_Stream/KiB:786432", bytes_per_s=10e9)]}
stages["benchmarks"] += limits["benchmarks"]  # one binary, one output
json.dump(stages, open(d + "/stages.json", "w"))
subprocess.run([sys.executable, src + "/bench/roofline.py", d + "/stages.json", d],
               check=True, stdout=subprocess.DEVNULL)
rec = {r["benchmark"]: r for r in json.load(open(d + "/roofline.json"))["stages"]}
fail = []
def near(what, got, want):
    if abs(got - want) > 1e-9 * max(1.0, abs(want)):
        fail.append("%s: %r, expected %r" % (what, got, want))
integ = rec["BM_Integration"]
# 462 bytes at the L1 rate (the state fits L1): 1 ns; 56 flops at 28 Gflop/s: 2 ns; 2 sqrt at 2 G/s: 1 ns
near("integration memory ns", integ["ns_at_limit"]["memory"], 1.0)
near("integration flops ns", integ["ns_at_limit"]["flops"], 2.0)
near("integration divider ns", integ["ns_at_limit"]["divider"], 1.0)
if integ["binding"] != "flops": fail.append("integration binds on %s, not flops" % integ["binding"])
near("integration measured / limit", integ["measured_over_limit"], 2.0)
pair = rec["BM_PairForces"]
# 2 near entries, 1 kept, 1 evaluated: 4*2 + 3 + 3 = 14 indexed loads (1 ns), 12 scattered adds (1 ns)
near("pair indexed ns", pair["ns_at_limit"]["indexed"], 2.0)
# 1 + 2 square roots at 2 G/s, 3 divisions at 4 G/s
near("pair divider ns", pair["ns_at_limit"]["divider"], 1.5 + 0.75)
near("pair share of the step", pair["share_of_step"], 0.25)
if pair["cache_level"] != "L1": fail.append("state of 1000 bytes placed in %s" % pair["cache_level"])
print("\n".join(fail) if fail else "PASS")
sys.exit(1 if fail else 0)
PY
