#!/bin/sh
# The report's first screen is computed from the record (reference_data/first_screen.json names
# its items; analysis/lib/first_screen.hpp gives each finding its word).
#   first_screen.sh readme SOURCE_DIR RECORDED_OUT   README.md's block is the screen the records
#                                                    give (make report-recorded wrote it)
#   first_screen.sh changed SOURCE_DIR BUILD_DIR RECORDED_OUT
#                                                    a copy of the record with one summary changed
#                                                    gives another screen, changed where it should
# Exit 1 with the difference, 0 when it holds.
set -eu
mode=$1 src=$2
case $mode in
readme)
  out=$3
  test -s "$out/first_screen.md" || { echo "no $out/first_screen.md (make report-recorded)"; exit 1; }
  block=$(mktemp)
  awk '/<!-- first-screen:end -->/ { on = 0 } on { print } /<!-- first-screen:begin -->/ { on = 1 }' \
    "$src/README.md" > "$block"
  if ! diff -u "$block" "$out/first_screen.md"; then
    echo "README.md's first screen is not what the records give: make readme-verdict"
    rm -f "$block"; exit 1
  fi
  rm -f "$block"
  echo "README.md's first screen is the records' ($(grep -c '^| ' "$out/first_screen.md") lines)"
  ;;
changed)
  build=$3 out=$4
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cp -r "$src/reference_data/summaries/sigma_sweep" "$src/reference_data/summaries/theta_sweep" "$work/"
  # the run at Theta 0.083, sigma 4: its Q_s doubled (the saturation ratio doubles with it)
  f=$(grep -l -E '"sediment.sigma": 4(\.0)?,?$' "$work"/sigma_sweep/*.json | xargs grep -l -E '"flow.shields": 0.083,?$')
  [ "$(echo "$f" | wc -w)" = 1 ] || { echo "not one run at Theta 0.083, sigma 4: $f"; exit 1; }
  awk '/"Q_s": \{/ { q = 1 } q && /"mean":/ { sub(/[-0-9.eE+]+,$/, sprintf("%.17g,", 2 * $2)); q = 0 } { print }' \
    "$f" > "$f.new" && mv "$f.new" "$f"
  screen() {
    "$build/analysis/bedload-check" --bands "$src/reference_data/paper_bands.json" --report "$work/R.md" \
      --first-screen "$src/reference_data/first_screen.json" \
      --findings "$src/reference_data/calibration_findings.json" --findings-runs "$1" \
      --stage-fits "$out/matched_stage/fits.json" --stage-runs "$src/reference_data/summaries/matched_stage" \
      --momentum-bound "$out/momentum/bound.json" \
      --first-screen-md "$2" paper="$out/paper/fits.json" 2> /dev/null
  }
  screen "$src/reference_data/summaries/sigma_sweep,$src/reference_data/summaries/theta_sweep" "$work/a.md"
  screen "$work/sigma_sweep,$work/theta_sweep" "$work/b.md"
  cmp -s "$out/first_screen.md" "$work/a.md" || { echo "the record's screen is not the report's"; exit 1; }
  if cmp -s "$work/a.md" "$work/b.md"; then echo "one summary changed, the same screen"; exit 1; fi
  # exactly the saturation line at Theta 0.083 moved (and its finding's word may follow it)
  moved=$(diff "$work/a.md" "$work/b.md" | grep -c '^>' || true)
  diff "$work/a.md" "$work/b.md" | grep '^>' | grep -q 'Q_s(sigma 4) / Q_s(sigma 1), Theta 0.083' ||
    { echo "the changed summary did not move the saturation item:"; diff "$work/a.md" "$work/b.md"; exit 1; }
  echo "one summary changed: $moved line(s) of the first screen moved, the saturation item among them"
  ;;
*) echo "usage: first_screen.sh readme|changed ..."; exit 2 ;;
esac
