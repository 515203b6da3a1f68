#!/bin/sh
# pipeline/progress.sh counts the runs of the studies its make plans, not every run under OUT
# (a make study-NAME after a make all once printed "172/166 runs done").
set -e
src=${1:?usage: progress_count.sh SOURCE_DIR}
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
mkrun() {  # study point done?
  mkdir -p "$out/$1/runs"; echo '{}' > "$out/$1/runs/$2.json"
  if [ "$3" = done ]; then sleep 0.01; touch -d '+1 second' "$out/$1/runs/$2.summary.json"; fi
}
mkrun theta_sweep p0000 done; mkrun theta_sweep p0001 done; mkrun theta_sweep p0002 todo
mkrun thresholds p0000 done; mkrun thresholds p0001 todo
sh "$src/pipeline/progress.sh" "$out" --start 2 thresholds
line=$(sh "$src/pipeline/progress.sh" "$out")
echo "$line"
case "$line" in "progress: 1/2 runs done"*) ;; *) echo "FAIL: want 1/2 for the one study"; exit 1 ;; esac
sh "$src/pipeline/progress.sh" "$out" --start 5 theta_sweep thresholds
line=$(sh "$src/pipeline/progress.sh" "$out")
case "$line" in "progress: 3/5 runs done"*) ;; *) echo "FAIL: want 3/5 over both studies, got: $line"; exit 1 ;; esac
sh "$src/pipeline/progress.sh" "$out" --stop
[ -z "$(sh "$src/pipeline/progress.sh" "$out")" ] || { echo "FAIL: progress after --stop"; exit 1; }
echo PASS
