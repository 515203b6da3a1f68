#!/bin/sh
# One progress line for a long `make all`: runs done of the total planned,
# elapsed time and a rough ETA (runs differ in cost, so it is a guide).
# usage: progress.sh OUT      (OUT/.progress holds: start time, total runs, runs done at start)
out=${1:?usage: progress.sh OUT}
[ -f "$out/.progress" ] || exit 0
read -r start total before < "$out/.progress"
done_now=$(ls "$out"/*/runs/p*.summary.json 2> /dev/null | wc -l)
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
