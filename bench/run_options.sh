#!/usr/bin/env bash
# What each fidelity option costs: ns per mobile particle-step of the default model and of
# each option alone (pipeline/readings/NAME.sets), on the bench's settled scenes
# (Theta = 0.083; sigma = 0.3, 1, 2, 4), one pinned core, the readings interleaved within
# each pass so that a slow spell hits them all. Prints a Markdown table of the medians over
# the passes and each option's median ratio to the default measured in the same pass, and
# writes OUT/options.json.
#   bench/run_options.sh BUILD_DIR OUT_DIR [STEPS] [PASSES] [READINGS...]
set -euo pipefail
build=$1; out=$2; steps=${3:-5000}; passes=${4:-3}; shift 4 || shift $#
readings=${*:-"default velocity_forcing fluctuations lift roughness_drag scattered_layer best"}
bedload=$build/engine/bedload
mkdir -p "$out"
cpu=$(( $(nproc) - 1 ))
pin=""; command -v taskset > /dev/null && pin="taskset -c $cpu"
manifest="$out/options_scene.json"
echo '{"flow.shields": 0.083, "time.dt": 5e-6, "output.progress": false}' > "$manifest"
kernel=$($bedload --version | sed -E 's/.*kernel ([a-z0-9]+).*/\1/')
host="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//') ($(nproc) cores), kernel $kernel"
echo "bench options: $host; $steps timed steps at dt = 5e-6 after 0.5 s settled, $passes passes; ${pin:-unpinned}" >&2
records="$out/options_passes.tsv"
: > "$records"
for pass in $(seq "$passes"); do
  for sigma in 0.3 1 2 4; do
    for r in $readings; do
      sets=$( (grep -v '^\s*#' "pipeline/readings/$r.sets" || true) | sed 's/^/--set /' | tr '\n' ' ')
      echo "+ [pass $pass] $bedload bench $manifest --set sediment.sigma=$sigma $sets--settle 0.5 --steps $steps" >&2
      # shellcheck disable=SC2086
      j=$($pin $bedload bench "$manifest" --set sediment.sigma=$sigma $sets --settle 0.5 --steps "$steps")
      ns=$(echo "$j" | sed 's/.*"ns_per_particle_step_median":\([0-9.e+-]*\).*/\1/')
      printf '%s\t%s\t%s\t%s\n' "$pass" "$sigma" "$r" "$ns" >> "$records"
    done
  done
done
python3 - "$records" "$out" "$host" "$steps" "$passes" <<'PY'
import json, statistics, sys
records, out, host, steps, passes = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
ns = {}
for line in open(records):
    p, sigma, r, v = line.split()
    ns.setdefault(r, {}).setdefault(sigma, {})[int(p)] = float(v)
sigmas = sorted({s for r in ns.values() for s in r}, key=float)
rows, doc = [], {"host": host, "steps": steps, "dt": 5e-6, "passes": passes, "readings": {}}
for r, by in ns.items():
    cells, entry = [], {}
    for s in sigmas:
        med = statistics.median(by[s].values())
        ratio = statistics.median(by[s][p] / ns["default"][s][p] for p in by[s]) if "default" in ns else float("nan")
        cells.append("%.1f (%.2f)" % (med, ratio))
        entry[s] = {"median_ns": med, "ratio_to_default": ratio, "passes": by[s]}
    rows.append("| %s | %s |" % (r, " | ".join(cells)))
    doc["readings"][r] = entry
json.dump(doc, open(out + "/options.json", "w"), indent=1)
md = ["ns per mobile particle-step, one core, dt = 5e-6 s, Theta = 0.083 (%s); medians over %d passes, "
      "in brackets the median over passes of the ratio to the default in the same pass" % (host, passes), "",
      "| reading | " + " | ".join("sigma = " + s for s in sigmas) + " |", "|---|" + "---|" * len(sigmas)] + rows
open(out + "/options.md", "w").write("\n".join(md) + "\n")
print("\n".join(md))
PY
