#!/usr/bin/env bash
# The physics guard has teeth: each deliberate change of the physics, given through --set, runs
# the guard's seed ensemble (pipeline/studies/ci_ensemble.json) and must fail its comparison
# with the baseline (reference_data/baselines/ensemble.json). Writes OUT/caught.md: which
# guarded quantities caught each. The unchanged engine passing is Pipeline.SeedEnsembleGuard.
# A change written report:KEY=VALUE is run and reported but not required to be caught (the
# drag +10 %, which the stress-forced column absorbs, and the friction 0.6 -> 0.5, which moves
# no quantity of these scenes beyond about two seed spreads, Eq. 10's viscous branch setting
# nearly all the tangential force: doc/tests.md).
#   tests/guard_catches_changes.sh SOURCE_DIR BUILD_DIR OUT_DIR JOBS KEY=VALUE|report:KEY=VALUE...
set -uo pipefail
src=$1 build=$2 out=$3 jobs=$4
shift 4
[ $# -gt 0 ] || { echo "usage: $0 SOURCE_DIR BUILD_DIR OUT_DIR JOBS KEY=VALUE..."; exit 2; }
rm -rf "$out" && mkdir -p "$out"
table="$out/caught.md"
{
  echo "| change (--set) | guarded quantities that fail | the three smallest p (Welch) |"
  echo "|---|---|---|"
} > "$table"
missed=0
for arg in "$@"; do
  change=${arg#report:}
  dir="$out/${change%%=*}"
  echo "guard: running the ensemble with --set $change"
  make -C "$src" --no-print-directory -j "$jobs" -f pipeline/run_study.mk STUDY=ci_ensemble \
    OUT="$dir" BUILD="$build" EXPAND_SETS="--set $change" PROGRESS= runs > "$dir.log" 2>&1 ||
    { cat "$dir.log"; echo "guard: the runs with --set $change failed"; exit 1; }
  "$build/analysis/bedload-ensemble" fit "$dir/ci_ensemble/runs" --out "$dir/ensemble.json" || exit 1
  "$build/analysis/bedload-ensemble" compare "$src/reference_data/baselines/ensemble.json" \
    "$dir/ensemble.json" --report "$dir/REPORT.md" > /dev/null
  rc=$?
  # rows: | `id` | baseline | now | p | verdict |
  failing=$(grep -c '| FAIL' "$dir/REPORT.md")
  guarded=$(grep -oE '[0-9]+ of [0-9]+ guarded' "$dir/REPORT.md" | head -1)
  # the three smallest p among the guarded rows, failing or not
  smallest=$(grep '^| `' "$dir/REPORT.md" | awk -F'|' '{p = $5; gsub(/ /, "", p); id = $2;
      gsub(/ /, "", id); if (p ~ /^[0-9.eE+-]+$/) print p, id}' |
    sort -g | head -3 | awk '{printf "%s%s (p %s)", (NR > 1 ? "; " : ""), $2, $1}')
  echo "| \`$change\` | $guarded fail | $smallest |" >> "$table"
  if [ "$rc" = 1 ] && [ "$failing" -gt 0 ]; then
    echo "guard: --set $change caught ($guarded fail)"
  elif [ "$rc" = 0 ] && [ "$arg" != "$change" ]; then
    echo "guard: --set $change not caught (reported, not required)"
  elif [ "$rc" = 0 ]; then
    echo "guard: --set $change NOT caught: the guard passed a physics change"
    missed=$((missed + 1))
  else
    echo "guard: the comparison for --set $change ended with exit code $rc"
    exit 1
  fi
done
cat "$table"
[ "$missed" = 0 ]
