#!/usr/bin/env bash
# Whole-run benchmark: our engine and LAMMPS on the same settled scenes
# (Theta = 0.083; sigma = 0.3, 1, 2, 4; dt = 1e-6), one core each, one after
# the other, in PASSES passes. Prints a Markdown table of the medians over the
# passes (ratios: medians of each pass's ratio) and writes OUT/bench.json with
# every pass's numbers.
#   bench/run_bench.sh BUILD_DIR OUT_DIR [STEPS] [PASSES]
set -euo pipefail
build=$1; out=$2; steps=${3:-20000}; passes=${4:-3}
bedload=$build/engine/bedload
mkdir -p "$out"
# both engines on the same pinned core: the two cores of a shared machine can
# differ by a third in speed for minutes at a time (measured), so only a ratio
# taken on one core is fair; passes interleave the engines so that a slow
# spell hits both, and the medians over passes shrug one off
cpu=$(( $(nproc) - 1 ))
pin=""; command -v taskset > /dev/null && pin="taskset -c $cpu"
manifest="$out/bench_scene.json"
echo '{"flow.shields": 0.083, "time.dt": 1e-6, "output.progress": false}' > "$manifest"
kernel=$($bedload --version | sed -E 's/.*kernel ([a-z0-9]+).*/\1/')
host="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//') ($(nproc) cores), kernel $kernel"
echo "bench: $host; $steps timed steps per engine and scene, $passes passes; settled 1 s at dt = 5e-6 first; ${pin:-unpinned}" >&2
have_lmp=1; command -v lmp > /dev/null || { have_lmp=0; echo "bench: lmp not found, LAMMPS columns are nan" >&2; }
records="$out/bench_passes.tsv"
: > "$records"
for pass in $(seq "$passes"); do
  for sigma in 0.3 1 2 4; do
    dir="$out/lammps_sigma$sigma"
    echo "+ [pass $pass] $bedload bench $manifest --set sediment.sigma=$sigma --steps $steps --lammps-dir $dir" >&2
    ours=$($pin $bedload bench "$manifest" --set sediment.sigma=$sigma --steps "$steps" --lammps-dir "$dir")
    nofb=$($pin $bedload bench "$manifest" --set sediment.sigma=$sigma --set flow.feedback=none --steps "$steps")
    n=$(echo "$ours" | sed 's/.*"n_mobile":\([0-9]*\).*/\1/')
    ns_ours=$(echo "$ours" | sed 's/.*"ns_per_particle_step_median":\([0-9.e+-]*\).*/\1/')
    ns_nofb=$(echo "$nofb" | sed 's/.*"ns_per_particle_step_median":\([0-9.e+-]*\).*/\1/')
    lmp_ns() {  # drag flag -> ns per mobile particle-step from LAMMPS's loop time
      if [ "$have_lmp" = 0 ]; then echo nan; return; fi
      local log="$dir/log.drag$1"
      (cd "$dir" && $pin lmp -in "$(cd - > /dev/null; pwd)/bench/lammps/in.bedload" -var dir . -var steps "$steps" -var drag "$1" -log none -echo none -screen log.drag$1 > /dev/null 2>&1) || { echo nan; return; }
      awk -v n="$n" '/^Loop time of/ {printf "%.2f", 1e9 * $4 / ($9 * n)}' "$log"
    }
    echo "+ [pass $pass] lmp -in bench/lammps/in.bedload -var dir $dir -var steps $steps -var drag 1 (and 0)" >&2
    l_drag=$(lmp_ns 1); l_nodrag=$(lmp_ns 0)
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$pass" "$sigma" "$n" "$ns_ours" "$ns_nofb" "$l_drag" "$l_nodrag" >> "$records"
  done
done
python3 - "$records" "$out" "$host" "$steps" "$passes" <<'EOF'
import json, math, statistics, sys
records, out, host, steps, passes = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
rows = {}
for line in open(records):
    p, sigma, n, ours, nofb, drag, nodrag = line.split()
    rows.setdefault(sigma, []).append({"pass": int(p), "n_mobile": int(n), "ours": float(ours), "ours_no_feedback": float(nofb),
                                       "lammps_drag": float(drag), "lammps_contacts_only": float(nodrag)})
def med(v):
    v = [x for x in v if not math.isnan(x)]
    return statistics.median(v) if v else float("nan")
def fmt(x):
    return "n/a" if math.isnan(x) else "%.1f" % x
table, scenes = [], []
for sigma, ps in rows.items():
    m = {k: med([p[k] for p in ps]) for k in ("ours", "ours_no_feedback", "lammps_drag", "lammps_contacts_only")}
    r = {"drag_over_ours": med([p["lammps_drag"] / p["ours"] for p in ps]),
         "contacts_over_ours": med([p["lammps_contacts_only"] / p["ours"] for p in ps]),
         "contacts_over_ours_no_feedback": med([p["lammps_contacts_only"] / p["ours_no_feedback"] for p in ps])}
    spread = "%.1f–%.1f" % (min(p["ours"] for p in ps), max(p["ours"] for p in ps))
    table.append("| %s | %d | %s (%s) | %s | %s | %s | %s | %s | %s |" % (
        sigma, ps[0]["n_mobile"], fmt(m["ours"]), spread, fmt(m["ours_no_feedback"]), fmt(m["lammps_drag"]),
        fmt(m["lammps_contacts_only"]), fmt(r["drag_over_ours"]), fmt(r["contacts_over_ours"]),
        fmt(r["contacts_over_ours_no_feedback"])))
    scenes.append({"sigma": float(sigma), "n_mobile": ps[0]["n_mobile"], "median_ns": m, "median_ratios": r, "passes": ps})
json.dump({"host": host, "steps": steps, "dt": 1e-6, "passes": passes, "scenes": scenes}, open(out + "/bench.json", "w"), indent=1)
md = ["ns per mobile particle-step, one core, dt = 1e-6 s, Theta = 0.083 (%s); medians over %d passes "
      "(each of ours: the median of 3 timed chunks); ratios: medians of each pass's ratio" % (host, passes), "",
      "| sigma | N | ours, full physics (range) | ours, no feedback | LAMMPS, drag | LAMMPS, contacts only "
      "| LAMMPS drag / ours | LAMMPS contacts / ours | LAMMPS contacts / ours no feedback |",
      "|---|---|---|---|---|---|---|---|---|"] + table
open(out + "/bench.md", "w").write("\n".join(md) + "\n")
print("\n".join(md))
EOF
