#!/bin/sh
# make all's progress line counts the runs it plans: every study's `bedload plan` (its first
# line) and the matched-stage template's runs at each of the four stages. A plan that prints
# more than one line must not break the count (it once did: make all stopped before any run).
#   progress_plan.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$src"
make --no-print-directory -f Makefile BEDLOAD_MAKE_INNER=1 BUILD="$build" OUT="$out" \
  MAKECMDGOALS=all progress-start > "$out/log" 2>&1 || { cat "$out/log"; exit 1; }
read -r _ total _ studies < "$out/.progress"
want=0
for s in $studies; do
  [ "$s" = matched_stage ] && f=pipeline/templates/matched_stage.json || f=pipeline/studies/$s.json
  n=$("$build/engine/bedload" plan "$f" | head -1 | sed -E 's/.*: ([0-9]+) runs.*/\1/')
  [ "$s" = matched_stage ] && n=$((4 * n))
  want=$((want + n))
done
[ "$total" = "$want" ] || { echo "make all plans $total runs, its studies' plans say $want"; exit 1; }
echo "make all plans $total runs over $(echo "$studies" | wc -w) studies, as their plans say"
