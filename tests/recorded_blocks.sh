#!/bin/sh
# A block of doc/model.md that the recorded report computes is what it computes today (the text
# between <!-- NAME:begin --> and <!-- NAME:end -->; make report-recorded wrote RECORDED_OUT):
#   recorded_blocks.sh stage SOURCE_DIR RECORDED_OUT   the paper's findings at its transport stage
#   recorded_blocks.sh bound SOURCE_DIR RECORDED_OUT   the momentum bound
# Exit 1 with the difference and the make target that rewrites the block, 0 when it holds.
set -eu
mode=$1 src=$2 out=$3
case $mode in
stage) name=stage-table file=$out/matched_stage/stage.md ;;
bound) name=momentum-bound file=$out/momentum/bound.md ;;
*) echo "usage: recorded_blocks.sh stage|bound SOURCE_DIR RECORDED_OUT"; exit 2 ;;
esac
test -s "$file" || { echo "no $file (make report-recorded)"; exit 1; }
block=$(mktemp)
trap 'rm -f "$block"' EXIT
awk -v n="$name" '$0 == "<!-- " n ":end -->" { on = 0 } on { print } $0 == "<!-- " n ":begin -->" { on = 1 }' \
  "$src/doc/model.md" > "$block"
test -s "$block" || { echo "doc/model.md has no $name block"; exit 1; }
if ! diff -u "$block" "$file"; then
  echo "doc/model.md's $name block is not what the records give: make doc-momentum-bound"
  exit 1
fi
echo "doc/model.md's $name block is the records' ($(grep -c '^| ' "$file") table rows)"
