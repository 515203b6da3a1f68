#!/usr/bin/env bash
# Cost against N: one settled 0.9 m x 0.45 m box (sigma = 2, Theta = 0.083,
# 103 pebbles) copied tile x tile times into ever larger periodic boxes, up to
# 31 x 31 (about 99 000 pebbles), each timed at dt = 1e-6 on one pinned core.
# Three passes over the sizes, median per size. Prints a Markdown table;
# writes OUT/scaling.json and OUT/scaling.dat.
#   bench/run_scaling.sh BUILD_DIR OUT_DIR [CPU]
set -euo pipefail
build=$1; out=$2
bedload=$build/engine/bedload
mkdir -p "$out"
cpu=${3:-$(( $(nproc) - 1 ))}
pin=""; command -v taskset > /dev/null && pin="taskset -c $cpu"
manifest="$out/scaling_scene.json"
echo '{"flow.shields": 0.083, "sediment.sigma": 2, "box.length_x": 0.9, "box.width_y": 0.45, "time.dt": 1e-6, "output.progress": false}' > "$manifest"
echo "scaling: tiles of $manifest on cpu $cpu" >&2
json="["; : > "$out/scaling.dat"
echo "# N  ns_per_particle_step(median of 3 passes)  state_bytes_per_pebble  max_rss_bytes_per_pebble  tile  ns_min  ns_max" >> "$out/scaling.dat"
tiles="1 2 3 5 10 17 31"
# three passes over all sizes: the speed of a shared core drifts over minutes,
# so each size is timed at three moments and the median kept
declare -A ns_of rss_of bytes_of n_of
for pass in 1 2 3; do
  for tile in $tiles; do
    # about 1e8 particle-steps per point, at least 600 steps
    steps=$(( 100000000 / (103 * tile * tile) )); (( steps < 600 )) && steps=600; (( steps > 30000 )) && steps=30000
    echo "+ [pass $pass] $pin $bedload bench $manifest --tile $tile --steps $steps" >&2
    r=$( { /usr/bin/time -f "%M" $pin "$bedload" bench "$manifest" --tile "$tile" --steps "$steps" 2> "$out/time.$tile"; } )
    rss_kb=$(tail -1 "$out/time.$tile"); rm -f "$out/time.$tile"
    read -r n ns b <<< "$(echo "$r" | python3 -c "
import json, sys
d = json.load(sys.stdin)
print(d['n_mobile'], d['ns_per_particle_step_median'], d['state_bytes_per_pebble'])")"
    ns_of[$tile]+="$ns "; rss_of[$tile]=$rss_kb; bytes_of[$tile]=$b; n_of[$tile]=$n
    json+="{\"tile\": $tile, \"pass\": $pass, \"max_rss_kb\": $rss_kb, \"run\": $r},"
  done
done
for tile in $tiles; do
  echo "${n_of[$tile]} ${ns_of[$tile]} ${bytes_of[$tile]} ${rss_of[$tile]} $tile" | python3 -c "
import sys
v = sys.stdin.read().split(); n, ns, b, rss, tile = int(v[0]), sorted(map(float, v[1:4])), float(v[4]), float(v[5]), v[6]
print(n, '%.1f' % ns[1], '%.0f' % b, '%.0f' % (1024 * rss / n), tile, '%.1f' % ns[0], '%.1f' % ns[2])" >> "$out/scaling.dat"
done
echo "${json%,}]" > "$out/scaling.json"
{
  echo "Cost against N (sigma = 2, Theta = 0.083, dt = 1e-6; one core; tiles of one settled box; median of 3 passes, range)"
  echo
  echo "| N pebbles | ns per particle-step | (range of 3 passes) | state bytes per pebble | peak RSS per pebble |"
  echo "|---|---|---|---|---|"
  grep -v '^#' "$out/scaling.dat" | while read -r n ns b rss tile lo hi; do echo "| $n | $ns | $lo–$hi | $b | $rss |"; done
} | tee "$out/scaling.md"
