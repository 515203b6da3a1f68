#!/bin/sh
# A table of the docs that a tool computes from recorded summaries is what the tool gives from
# them today (the block between <!-- NAME:begin --> and <!-- NAME:end --> of the doc):
#   generated_tables.sh bias SOURCE_DIR BUILD_DIR        doc/speed.md's time-step bias table
#   generated_tables.sh thresholds SOURCE_DIR BUILD_DIR  doc/model.md's threshold table
#   generated_tables.sh model SOURCE_DIR BUILD_DIR       reference_data/error_model.json
#   generated_tables.sh scatter SOURCE_DIR BUILD_DIR     doc/numerics.md's errors against seeds
#   generated_tables.sh twins SOURCE_DIR BUILD_DIR       doc/numerics.md's one run's scatter
#   generated_tables.sh stage SOURCE_DIR BUILD_DIR       doc/model.md's findings at the paper's
#                                                        transport stage, as BUILD_DIR/recorded's
#                                                        report computed them (make report-recorded)
#   generated_tables.sh bound SOURCE_DIR BUILD_DIR       doc/model.md's momentum bound, the same
# Exit 1 with the difference and the make target that rewrites the block, 0 when it holds.
set -eu
mode=$1 src=$2 build=$3
fit=$build/analysis/bedload-fit
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case $mode in
bias)
  doc=$src/doc/speed.md name=time-step-bias target=doc-bias-table
  "$fit" bias "$src/reference_data/summaries/time_step_bias" --knob time.dt --reference 1e-6 \
    --tied contact.stiffness --out "$work/bias.json" --markdown "$work/table.md" > /dev/null ;;
thresholds)
  doc=$src/doc/model.md name=threshold-study target=doc-threshold-table
  "$fit" thresholds "$src/reference_data/summaries/thresholds" --out "$work/thresholds.json" \
    --markdown "$work/table.md" > /dev/null 2>&1 ;;
model)
  "$fit" bias "$src/reference_data/summaries/time_step_bias" --knob time.dt --reference 1e-6 \
    --tied contact.stiffness --out "$work/model.json" > /dev/null
  if ! cmp -s "$work/model.json" "$src/reference_data/error_model.json"; then
    echo "reference_data/error_model.json is not the recorded bias studies' table: make error-model"
    exit 1
  fi
  echo "reference_data/error_model.json is the recorded bias studies' table"; exit 0 ;;
scatter)
  doc=$src/doc/numerics.md name=seed-scatter target=doc-seed-scatter
  rec=$src/reference_data/summaries
  "$fit" scatter "$rec/matched_stage" "$rec/thresholds" "$rec/time_step_bias" \
    "$rec/momentum/momentum_mu" --markdown "$work/table.md" > /dev/null ;;
twins)
  doc=$src/doc/numerics.md name=estimator-twins target=doc-estimator-twins
  "$fit" bias "$src/reference_data/summaries/estimator_twins" --knob time.dt --reference 1e-5 \
    --markdown "$work/table.md" > /dev/null ;;
stage|bound)
  doc=$src/doc/model.md target=doc-momentum-bound
  if [ "$mode" = stage ]; then name=stage-table file=$build/recorded/matched_stage/stage.md
  else name=momentum-bound file=$build/recorded/momentum/bound.md; fi
  test -s "$file" || { echo "no $file (make report-recorded)"; exit 1; }
  cp "$file" "$work/table.md" ;;
*) echo "usage: generated_tables.sh bias|thresholds|model|scatter|twins|stage|bound SOURCE_DIR BUILD_DIR"; exit 2 ;;
esac
awk -v n="$name" '$0 == "<!-- " n ":end -->" { on = 0 } on { print } $0 == "<!-- " n ":begin -->" { on = 1 }' \
  "$doc" > "$work/block.md"
test -s "$work/block.md" || { echo "$doc has no $name block"; exit 1; }
if ! diff -u "$work/block.md" "$work/table.md"; then
  echo "$doc's $name table is not what the recorded summaries give: make $target"
  exit 1
fi
echo "$doc's $name table is the record's ($(grep -c '^| ' "$work/table.md") rows)"
