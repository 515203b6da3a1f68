#!/bin/sh
# Follows pipeline/README.md, "Adding a study", with a toy study in a scratch
# folder (the tree is not touched): a new JSON file, its cost, its runs and
# fits, its figure from a new gnuplot script, and a report section with a
# checked item. Exit 1 at the first step that does not give what the recipe
# promises.
set -eu
src=${1:?usage: new_study_recipe.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: new_study_recipe.sh SOURCE_DIR BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
fail() { echo "new-study recipe, step $1: $2"; exit 1; }

# 1. the study file: four tiny runs (a 0.4 m box, 0.3 s each)
cat > "$work/toy.json" <<'JSON'
{
  "_comment": "A toy study: Q_s against sigma at two Theta, in a small box, for the recipe's test.",
  "base": {"box.length_x": 0.4, "box.width_y": 0.4, "time.dt": 1e-5, "time.duration": 0.3,
           "time.transient": 0.1, "output.window": 0.05, "output.snapshot_interval": 0},
  "sweep": {"flow.shields": [0.1, 0.2], "sediment.sigma": [0.3, 1.0]}
}
JSON
# 2. its cost, before anything runs
"$build/engine/bedload" plan "$work/toy.json" | tee "$work/plan.txt"
grep -q ': 4 runs' "$work/plan.txt" || fail 2 "bedload plan does not count the 4 runs"
# 3. runs and fits
make --no-print-directory -f pipeline/run_study.mk STUDY=toy STUDY_FILE="$work/toy.json" \
  OUT="$work/out" BUILD="$build" PROGRESS=true > "$work/make.log" 2>&1 || { cat "$work/make.log"; fail 3 "make failed"; }
test -s "$work/out/toy/fits.json" || fail 3 "no out/toy/fits.json"
for t in runs qs_vs_sigma phie_vs_sigma qs_vs_theta; do
  test -s "$work/out/toy/tables/$t.dat" || fail 3 "no table $t.dat"
done
# 4. its figure, by the script contract (common.gp, output.gp, `tables`, nodata.gp)
cat > "$work/toy.gp" <<'GP'
# Toy: Q_s against sigma, one curve per Theta (the new-study recipe's test).
load "figures/common.gp"
name = "toy"; load "figures/output.gp"
f = tables."/qs_vs_sigma.dat"
if (!file_ok(f)) { missing = f; load "figures/nodata.gp"; exit }
set xlabel "{/Symbol s}"; set ylabel "Q_s (kg m^{-1} s^{-1})"
plot for [j=0:blocks(f)-1] f index j u 1:2:3 w yerrorbars ls j+1 t "{/Symbol Q} = ".title_of(f, j)
GP
mkdir -p "$work/out/figures"  # (make study-NAME makes it)
gnuplot -e "out='$work/out'; tables='$work/out/toy/tables'" "$work/toy.gp" || fail 4 "gnuplot failed"
test -s "$work/out/figures/toy.png" || fail 4 "no out/figures/toy.png"
# 5. a report section: a caption line and a checked item (a band no run can miss)
echo "toy Toy: Q_s against sigma" > "$work/captions.txt"
cat > "$work/bands.json" <<'JSON'
{"source": "the recipe's test",
 "items": [{"id": "toy_qt", "what": "Eq. 23 Q_t at Theta 0.2", "study": "toy",
            "fit": {"law": "eq23_cover_saturation", "where": {"theta": 0.2}},
            "parameter": "Q_t", "band": [-1e9, 1e9], "figure": "toy"}]}
JSON
"$build/analysis/bedload-check" --bands "$work/bands.json" --report "$work/out/REPORT.md" \
  --figures "$work/captions.txt" toy="$work/out/toy/fits.json" 2> "$work/check.log" || true
grep -q '^### Toy: Q_s against sigma' "$work/out/REPORT.md" || fail 5 "no figure section in REPORT.md"
grep -q 'figures/toy.png' "$work/out/REPORT.md" || fail 5 "the section does not show the figure"
grep -q '| toy_qt |' "$work/out/REPORT.md" || fail 5 "the checked item is not in the report"
"$build/analysis/bedload-html" "$work/out/REPORT.md" "$work/out/report.html" "toy" > /dev/null
grep -q 'data:image/png;base64' "$work/out/report.html" || fail 5 "the page does not embed the figure"
echo "new-study recipe: study file, plan, runs and fits, figure and report section as promised"
