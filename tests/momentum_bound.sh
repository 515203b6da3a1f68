#!/bin/sh
# Every recorded run of a momentum-conserving flow lies within the momentum bound (doc/model.md),
# with mu_eff measured on the bound's own scenes (reference_data/summaries/momentum/momentum_mu),
# not on the runs it is tested on.
#   momentum_bound.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
rec=$src/reference_data/summaries
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/analysis/bedload-fit" thresholds "$rec/thresholds" --out "$work/thresholds.json" > /dev/null
runs=""
for d in theta_sweep sigma_sweep roughness_chi roughness_hb fig03 fig05 matched_stage thresholds \
         time_step_bias calibration mask_test estimator_twins momentum/momentum_velocity; do
  test -d "$rec/$d" || { echo "no $rec/$d"; exit 1; }
  runs="$runs --runs $rec/$d"
done
# shellcheck disable=SC2086
if ! "$build/analysis/bedload-fit" momentum-bound "$rec/momentum/momentum_mu" \
    --bands "$src/reference_data/paper_bands.json" $runs --theta-c-from "$work/thresholds.json" \
    --out "$work/bound.json" --strict > "$work/bound.md"; then
  cat "$work/bound.md"; echo "a recorded run lies beyond the momentum bound"; exit 1
fi
# a test with runs to hold: the sweeps, the threshold and matched-stage studies and the runs forced
# by velocity each give it some
for d in theta_sweep sigma_sweep matched_stage thresholds/threshold_rest momentum/momentum_velocity; do
  n=$(grep -o "\"$rec/$d/\": [0-9]*" "$work/bound.json" | sed 's/.*: //')
  [ "${n:-0}" -gt 0 ] || { echo "no run of $d on the scenes' bed, reading and Theta: nothing to hold"; exit 1; }
done
n=$(grep -o '"runs_tested": [0-9]*' "$work/bound.json" | sed 's/.*: //')
echo "$n recorded runs on the scenes' bed, reading and Theta: all within the momentum bound"
