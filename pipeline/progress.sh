#!/bin/sh
# One progress line for a long `make all`: runs done of the total planned,
# elapsed time and a rough ETA (runs differ in cost, so it is a guide).
# usage: progress.sh OUT --start TOTAL STUDY...  (once per make: OUT/.progress := now, TOTAL,
#                                                 runs of those studies done now, the studies)
#        progress.sh OUT --stop                  (a make that plans no runs: no progress lines)
#        progress.sh OUT                         (after each run: one line; nothing without OUT/.progress)
out=${1:?usage: progress.sh OUT [--start TOTAL STUDY... | --stop]}
# runs done in the studies named (OUT/STUDY/runs): a run is done when its
# summary is newer than its manifest (as make decides)
count_done() {
  n=0
  for study in $studies; do
    for m in "$out/$study"/runs/p*[0-9].json; do
      [ -e "$m" ] || continue
      s=${m%.json}.summary.json
      [ "$s" -nt "$m" ] && n=$((n + 1))
    done
  done
  echo $n
}
if [ "${2:-}" = "--start" ]; then
  total=${3:?--start needs the number of runs planned}
  shift 3
  studies="$*"
  mkdir -p "$out"
  echo "$(date +%s) $total $(count_done) $studies" > "$out/.progress"
  exit 0
fi
if [ "${2:-}" = "--stop" ]; then
  rm -f "$out/.progress"
  exit 0
fi
[ -f "$out/.progress" ] || exit 0
read -r start total before studies < "$out/.progress"
done_now=$(count_done)
now=$(date +%s)
elapsed=$((now - start))
new=$((done_now - before))
left=$((total - done_now))
[ "$left" -lt 0 ] && left=0
if [ "$new" -gt 0 ] && [ "$elapsed" -gt 0 ]; then
  eta=$((left * elapsed / new))
  eta_text=$(printf '%d min %02d s' $((eta / 60)) $((eta % 60)))
else
  eta_text="unknown"
fi
printf 'progress: %d/%d runs done, %d min %02d s elapsed, ETA %s\n' "$done_now" "$total" \
  $((elapsed / 60)) $((elapsed % 60)) "$eta_text"
