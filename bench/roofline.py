#!/usr/bin/env python3
"""Each stage of a step against the limits of the core it ran on (make bench).

    bench/roofline.py STAGES_JSON OUT_DIR

STAGES_JSON is bench_stages' Google Benchmark output: ns per pebble-step of
each stage, the scene's contact counts per pebble as counters of
BM_PairForces, and this core's limits (bench_limits.cpp: clock, stream
bandwidth at each cache level, vector flops, square roots and divisions,
scattered adds and indexed loads), their repetitions interleaved at random in
one run. Writes OUT_DIR/roofline.md and OUT_DIR/roofline.json.

The work of each stage is counted from the source, per pebble and per
contact entry (WORK below, each with the loop it counts), times the scene's
counts. A stage's limit is the largest of the times its work needs at the
measured rates:
  memory   the bytes it must read and write once per step (each array it
           touches, each list entry it streams), at the stream bandwidth of
           the cache level the whole state fits in;
  flops    additions, multiplications, min and max, at the vector peak;
  divider  square roots and divisions (one unit does both on the x86 cores
           we run on), each at its measured vector rate;
  indexed  loads at addresses read from a list (a partner's position) and
           read-modify-write adds to a pebble picked by a list, at the rates
           of the random loads and scattered adds.
measured / limit says how far the stage is from what this core allows for
that work; the binding ceiling is named. A compare or a select is not a
flop here, nor is a load of a value already loaded in the same pass.
"""
import json
import os
import subprocess
import sys


def getconf(name, default):
    try:
        return int(subprocess.run(["getconf", name], capture_output=True, text=True).stdout.strip()) or default
    except (OSError, ValueError):
        return default


def cpu_name():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return "%s (%d cores)" % (line.split(":", 1)[1].strip(), os.cpu_count() or 0)
    except OSError:
        pass
    return "unknown CPU"


def medians(path):
    data = json.load(open(path))
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            out[b["run_name"]] = b
    return out


# Work per pebble-step of each stage: (bytes, flops, sqrt, div, indexed loads, scattered adds),
# as functions of the scene's counts c (per pebble).
def integration(c):
    # kick_drift_pass<false>: reads x y z v f room (10 doubles), writes x y z v p speed room (11);
    # 33 flops, 2 square roots. Spins: reads w t (6), writes w pw (6), 9 flops.
    # final_kick: reads v w f t (12), writes v w (6), 12 flops. close_step: the momentum sum
    # reads vx (1 flop), the contact flags (3 bytes), weigh_bed_contacts reads on was counts
    # since weight speed and writes weight (35 bytes), static_speed_limit_now reads speed (1 max).
    return dict(bytes=8 * (21 + 12 + 18) + 8 + 3 + 35 + 8, flops=33 + 9 + 12 + 1 + 1, sqrt=2, div=0,
                loads=0, rmw=0)


# The contact law with its batch geometry (contacts.cpp evaluate_batch and contact.hpp
# contact_force): |d|, 1/|d|, n, g = v + r s x n, delta (47 flops, 1 sqrt, 1 division), the law
# (39 flops, 1 sqrt for |v_s|, 2 divisions: the edge ramp and T/|v_s|).
LAW = dict(flops=86, sqrt=2, div=3)


def fluid_and_plane(c):
    # body_forces: reads z p pw drag_x drag_c (9 doubles) and two nodes of the flow table,
    # writes f t drag_x drag_c (8) and the flag; 22 flops, 1 square root (the drag).
    fluid = dict(bytes=8 * 9 + 16 + 8 * 8 + 1, flops=22, sqrt=1, div=0, loads=1, rmw=0)
    # plane_forces: per pebble of the near list its index, z and p_z (20 bytes); per contact kept
    # p_x p_y p_z pw_x pw_y (5 indexed loads), the law (n = -e_z: 39 flops, 1 sqrt, 2 divisions)
    # with g (4 flops) and the torque (2), 4 sums, the bed weight, 5 scattered adds
    near, kept = c["plane_near"], c["plane_kept"]
    return dict(bytes=fluid["bytes"] + 20 * near, flops=fluid["flops"] + kept * (39 + 4 + 2 + 4),
                sqrt=fluid["sqrt"] + kept, div=2 * kept, loads=fluid["loads"] + kept * 6, rmw=5 * kept)


def pair_contacts(c):
    near, kept, ev = c["near"], c["within_reach"], c["evaluated"]
    # once per pebble: x y z speed p pw read, f t read and written (the state the stage needs)
    # the scan, per near-list entry: i j and the image shift streamed (24 bytes), the partner's
    # x y z speed (4 indexed loads), 17 flops; per entry kept: i j d stored (32 bytes)
    # the approach filter, per kept: the partner's p (3 indexed loads), d re-read, 18 flops and
    # 1 sqrt, 2 ints and 6 doubles stored; per evaluated: the spins (3 indexed loads, 3 flops)
    # the law per evaluated contact (LAW); the flush: 12 scattered adds and 3 sums
    return dict(bytes=8 * 10 + 8 * 12 + 24 * near + 32 * kept + (24 + 56) * kept + 48 * ev,
                flops=17 * near + 18 * kept + (3 + LAW["flops"] + 3) * ev, sqrt=kept + LAW["sqrt"] * ev,
                div=LAW["div"] * ev, loads=4 * near + 3 * kept + 3 * ev, rmw=12 * ev)


def bedrock_contacts(c):
    near, kept, ev = c["bed_near"], c["bed_within_reach"], c["bed_evaluated"]
    # per near entry: i k and the shift streamed (24 bytes), the sphere's x y z (3 indexed loads),
    # 15 flops; per kept: the filter (15 flops, 1 sqrt), i's p (3 indexed loads), stores as for
    # pairs; per evaluated: the spins (3 loads), the law, 6 scattered adds, 4 sums, the weight
    return dict(bytes=24 * near + (32 + 24 + 48) * kept + 24 * ev,
                flops=15 * near + 15 * kept + (LAW["flops"] + 4) * ev, sqrt=kept + LAW["sqrt"] * ev,
                div=LAW["div"] * ev, loads=3 * near + 3 * kept + 4 * ev, rmw=6 * ev)


STAGES = [("integration (two half kicks, drift, step sums)", "BM_Integration", integration),
          ("fluid forces and plane contacts", "BM_FluidAndPlane", fluid_and_plane),
          ("pebble-pebble contacts", "BM_PairForces", pair_contacts),
          ("pebble-bedrock contacts", "BM_BedrockForces", bedrock_contacts)]


def main():
    stages_path, out = sys.argv[1:3]
    st = medians(stages_path)  # the stages and the limits (one binary)
    rate = {"clock": st["BM_Clock"]["cycles_per_s"], "flops": st["BM_Flops"]["flops_per_s"],
            "sqrt": st["BM_Sqrt"]["per_s"], "div": st["BM_Div"]["per_s"],
            "rmw": st["BM_ScatterAdd"]["per_s"], "loads": st["BM_GatherLoad"]["per_s"]}
    bw = {k: st["BM_Stream/KiB:%d" % kib]["bytes_per_s"] for k, kib in
          (("L1", 24), ("L2", 384), ("L3", 8192), ("DRAM", 786432))}
    cache = {"L1": getconf("LEVEL1_DCACHE_SIZE", 32 << 10), "L2": getconf("LEVEL2_CACHE_SIZE", 1 << 20),
             "L3": getconf("LEVEL3_CACHE_SIZE", 32 << 20)}
    rows, records, totals = [], [], []
    sigmas = sorted({int(k.split(":")[1]) for k in st if k.startswith("BM_PairForces/")})
    for s10 in sigmas:
        pf = st["BM_PairForces/sigma_x10:%d" % s10]
        counts = {k[:-len("_per_particle")]: v for k, v in pf.items() if k.endswith("_per_particle")}
        full = st["BM_FullStep/sigma_x10:%d" % s10]["ns_per_particle"] * 1e9
        state = counts["state_bytes"] * pf["pebbles"]
        level = next((k for k in ("L1", "L2", "L3") if state <= cache[k]), "DRAM")
        sum_measured = sum_limit = 0.0
        for label, name, work_of in STAGES:
            measured = st["%s/sigma_x10:%d" % (name, s10)]["ns_per_particle"] * 1e9
            w = work_of(counts)
            t = {"memory": 1e9 * w["bytes"] / bw[level], "flops": 1e9 * w["flops"] / rate["flops"],
                 "divider": 1e9 * (w["sqrt"] / rate["sqrt"] + w["div"] / rate["div"]),
                 "indexed": 1e9 * (w["loads"] / rate["loads"] + w["rmw"] / rate["rmw"])}
            bound = max(t, key=t.get)
            ratio = measured / t[bound] if t[bound] > 0 else None  # a stage with no work here
            sum_measured += measured
            sum_limit += t[bound]
            records.append({"sigma": s10 / 10, "stage": label, "benchmark": name, "ns_measured": measured,
                            "share_of_step": measured / full, "work": w, "ns_at_limit": t, "binding": bound,
                            "measured_over_limit": ratio, "cache_level": level})
            rows.append("| %g | %s | %.2f | %.0f | %.0f | %.1f | %.1f | %.2f | %.2f | %.2f | %.2f | %s | %s |" % (
                s10 / 10, label, measured, w["bytes"], w["flops"], w["sqrt"] + w["div"], w["loads"] + w["rmw"],
                t["memory"], t["flops"], t["divider"], t["indexed"], bound, "n/a" if ratio is None else "%.1f" % ratio))
        totals.append({"sigma": s10 / 10, "pebbles": pf["pebbles"], "full_step_ns": full,
                       "stages_ns": sum_measured, "stages_at_limit_ns": sum_limit})
    clock = rate["clock"] / 1e9
    reps = st["BM_Clock"].get("repetitions", "?")
    head = ["Stages against this core's limits (bench/roofline.py): %s; clock %.2f GHz (a chain of dependent adds);"
            " stream %s GB/s (L1 / L2 / L3 / DRAM); %.0f Gflop/s vector multiply-add; %.2f G square roots/s, "
            "%.2f G divisions/s; %.2f G scattered adds/s, %.2f G indexed loads/s. Work per pebble-step counted "
            "from the source times the scene's contact counts; memory at the bandwidth of the level the state "
            "fits in; medians of %s interleaved repetitions." % (cpu_name(), clock, " / ".join("%.0f" % (bw[k] / 1e9) for k in bw),
                           rate["flops"] / 1e9, rate["sqrt"] / 1e9, rate["div"] / 1e9, rate["rmw"] / 1e9,
                           rate["loads"] / 1e9, reps), "",
            "| σ | stage | ns measured | bytes | flops | sqrt + div | indexed loads + adds | ns memory | ns flops "
            "| ns divider | ns indexed | binding | measured / limit |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    tail = ["", "The step against the sum of its four main stages' limits (the rest of a step: list builds, "
            "the fluid's own stage, samples):", "",
            "| σ | N | full step, ns | the four stages, ns | the four at their limits, ns |", "|---|---|---|---|---|"]
    tail += ["| %g | %d | %.1f | %.1f | %.1f |" % (t["sigma"], t["pebbles"], t["full_step_ns"], t["stages_ns"],
                                                 t["stages_at_limit_ns"]) for t in totals]
    text = "\n".join(head + rows + tail) + "\n"
    open(os.path.join(out, "roofline.md"), "w").write(text)
    json.dump({"rates": rate, "bandwidth": bw, "cache_bytes": cache, "stages": records, "steps": totals},
              open(os.path.join(out, "roofline.json"), "w"), indent=1)
    print(text, end="")


if __name__ == "__main__":
    main()
