#!/usr/bin/env bash
# Whole-run benchmark: our engine and LAMMPS on the same settled scenes
# (Theta = 0.083; sigma = 0.3, 1, 2, 4; dt = 1e-6), one core each, one after
# the other. Prints a Markdown table and writes OUT/bench.json.
#   bench/run_bench.sh BUILD_DIR OUT_DIR [STEPS]
set -euo pipefail
build=$1; out=$2; steps=${3:-20000}
bedload=$build/engine/bedload
mkdir -p "$out"
# both engines on the same pinned core: the two cores of a shared machine can
# differ by a third in speed for minutes at a time (measured), so only a ratio
# taken on one core is fair
cpu=$(( $(nproc) - 1 ))
pin=""; command -v taskset > /dev/null && pin="taskset -c $cpu"
manifest="$out/bench_scene.json"
echo '{"flow.shields": 0.083, "time.dt": 1e-6, "output.progress": false}' > "$manifest"
host="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//') ($(nproc) cores)"
echo "bench: $host; $steps timed steps per engine and scene; settled 1 s at dt = 5e-6 first; ${pin:-unpinned}" >&2
json="["
rows=""
for sigma in 0.3 1 2 4; do
  dir="$out/lammps_sigma$sigma"
  echo "+ $bedload bench $manifest --set sediment.sigma=$sigma --steps $steps --lammps-dir $dir" >&2
  ours=$($pin $bedload bench "$manifest" --set sediment.sigma=$sigma --steps "$steps" --lammps-dir "$dir")
  nofb=$($pin $bedload bench "$manifest" --set sediment.sigma=$sigma --set flow.feedback=false --steps "$steps")
  n=$(echo "$ours" | sed 's/.*"n_mobile":\([0-9]*\).*/\1/')
  ns_ours=$(echo "$ours" | sed 's/.*"ns_per_particle_step_median":\([0-9.e+-]*\).*/\1/')
  ns_nofb=$(echo "$nofb" | sed 's/.*"ns_per_particle_step_median":\([0-9.e+-]*\).*/\1/')
  lmp_ns() {  # drag flag -> ns per mobile particle-step from LAMMPS's loop time
    if ! command -v lmp > /dev/null; then echo nan; return; fi
    local log="$dir/log.drag$1"
    (cd "$dir" && $pin lmp -in "$(cd - > /dev/null; pwd)/bench/lammps/in.bedload" -var dir . -var steps "$steps" -var drag "$1" -log none -echo none -screen log.drag$1 > /dev/null 2>&1) || { echo nan; return; }
    awk -v n="$n" '/^Loop time of/ {printf "%.1f", 1e9 * $4 / ($9 * n)}' "$log"
  }
  echo "+ lmp -in bench/lammps/in.bedload -var dir $dir -var steps $steps -var drag 1 (and 0)" >&2
  l_drag=$(lmp_ns 1); l_nodrag=$(lmp_ns 0)
  ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "nan" || b == "nan" || b == 0) print "n/a"; else printf "%.1f", a / b }'; }
  rows+="| $sigma | $n | $(printf %.1f "$ns_ours") | $(printf %.1f "$ns_nofb") | $l_drag | $l_nodrag | $(ratio "$l_drag" "$ns_ours") | $(ratio "$l_nodrag" "$ns_nofb") |"$'\n'
  json+="{\"sigma\": $sigma, \"n_mobile\": $n, \"ours\": $ours, \"ours_no_feedback\": $nofb, \"lammps_drag_ns\": \"$l_drag\", \"lammps_contacts_only_ns\": \"$l_nodrag\"},"
done
json="${json%,}]"
echo "{\"host\": \"$host\", \"steps\": $steps, \"dt\": 1e-6, \"scenes\": $json}" > "$out/bench.json"
{
  echo "ns per mobile particle-step, one core, dt = 1e-6 s, Theta = 0.083 ($host; medians of 3 for ours)"
  echo
  echo "| sigma | N | ours, full physics | ours, no feedback | LAMMPS, drag | LAMMPS, contacts only | LAMMPS drag / ours | LAMMPS contacts / ours no feedback |"
  echo "|---|---|---|---|---|---|---|---|"
  printf "%s" "$rows"
} | tee "$out/bench.md"
