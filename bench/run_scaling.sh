#!/usr/bin/env bash
# Cost against N: one settled 0.9 m x 0.45 m box (sigma = 2, Theta = 0.083,
# 103 pebbles) copied tile x tile times into ever larger periodic boxes, up to
# 31 x 31 (about 99 000 pebbles), each timed at dt = 1e-6 on one pinned core.
# Prints a Markdown table; writes OUT/scaling.json and OUT/scaling.dat.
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
echo "# N  ns_per_particle_step  state_bytes_per_pebble  max_rss_bytes_per_pebble  tile" >> "$out/scaling.dat"
for tile in 1 2 3 5 10 17 31; do
  # about 3e8 particle-steps per point, at least 600 steps
  steps=$(( 300000000 / (103 * tile * tile) )); (( steps < 600 )) && steps=600; (( steps > 60000 )) && steps=60000
  echo "+ $pin $bedload bench $manifest --tile $tile --steps $steps" >&2
  r=$( { /usr/bin/time -f "%M" $pin "$bedload" bench "$manifest" --tile "$tile" --steps "$steps" 2> "$out/time.$tile"; } )
  rss_kb=$(tail -1 "$out/time.$tile"); rm -f "$out/time.$tile"
  line=$(echo "$r" | python3 -c "
import json, sys
d = json.load(sys.stdin); n = d['n_mobile']
print(n, '%.1f' % d['ns_per_particle_step_median'], '%.0f' % d['state_bytes_per_pebble'], '%.0f' % (1024 * $rss_kb / n), $tile)")
  echo "$line" >> "$out/scaling.dat"
  json+="{\"tile\": $tile, \"max_rss_kb\": $rss_kb, \"run\": $r},"
done
echo "${json%,}]" > "$out/scaling.json"
{
  echo "Cost against N (sigma = 2, Theta = 0.083, dt = 1e-6; one core; tiles of one settled box)"
  echo
  echo "| N pebbles | ns per particle-step | state bytes per pebble | peak RSS per pebble |"
  echo "|---|---|---|---|"
  grep -v '^#' "$out/scaling.dat" | while read -r n ns b rss tile; do echo "| $n | $ns | $b | $rss |"; done
} | tee "$out/scaling.md"
