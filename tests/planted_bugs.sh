#!/usr/bin/env bash
# Does the suite have teeth? Plants one bug at a time in a scratch copy of the
# tree, in every layer a user reads (the engine, the output files, the summaries,
# the fits, the verdict, the figures' tables), rebuilds it and runs the everyday
# suite (make test's ctest, without the seed-ensemble guard: SUITE_EXCLUDE), and
# lists the tests that caught each bug. On demand (make planted-bugs), not in CI:
# a build and a suite run per bug.
#   tests/planted_bugs.sh SOURCE_DIR [OUT.md]
set -euo pipefail
src=$(cd "${1:?usage: planted_bugs.sh SOURCE_DIR [OUT.md]}" && pwd)
out=${2:-}
# the table's path as given from where the script was started (it works in a scratch copy)
[ -z "$out" ] || out=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git -C "$src" ls-files -z | (cd "$src" && xargs -0 cp --parents -t "$work")
cd "$work"
echo "+ cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1
cmake --build build -j "$(nproc)" >> build.log 2>&1 || { tail -30 build.log; exit 1; }

# layer | name | file | the text | the text with the bug
bugs=(
  "engine|a sign flip in the tangential force|engine/core/contact.hpp|const double scale = s2 > 0 ? t_over_s : 0.0;|const double scale = s2 > 0 ? -t_over_s : 0.0;"
  "engine|a dropped factor in the drag (6 pi eta R as pi eta R)|engine/physics/step.cpp|m.drag = {p.drag_scale * (6 * kPi * p.viscosity * p.radius),|m.drag = {p.drag_scale * (kPi * p.viscosity * p.radius),"
  "engine|an off-by-one slice in phi (the momentum balance's volume shares one slice up)|engine/physics/fluid_models/momentum_balance.cpp|  return k0;|  return std::min(k0 + 1, n - 1);"
  "engine|an off-by-one slice in phi (the roughness spheres' volume one slice up)|engine/core/fluid.hpp|volume[k] += next - below;|volume[std::min(k + 1, n - 1)] += next - below;"
  "engine|a resume from step 0 (the checkpoint never read)|engine/run/run.cpp|if (opt_.resume && !opt_.checkpoint_path.empty()) {|if (false && opt_.resume) {"
  "engine|a kernel that returns early (the AVX-512 pair forces do nothing)|engine/physics/contacts.cpp|void pair_forces(const Model& m, State& s) {|void pair_forces(const Model& m, State& s) {\n#ifdef BEDLOAD_AVX512\n  return;\n#endif"
  "output files|the velocity frames written from the positions|engine/io/output_h5.cpp|frames(peb, \"velocity\", r.snapshots, r.snapshots.velocity, n, \"m/s\");|frames(peb, \"velocity\", r.snapshots, r.snapshots.position, n, \"m/s\");"
  "output files|the box edges written as y, x, z|engine/io/output_h5.cpp|attr_doubles(box, \"edges\", {p.box_x, p.box_y, p.box_z});|attr_doubles(box, \"edges\", {p.box_y, p.box_x, p.box_z});"
  "output files|every XDMF frame selects frame 0|engine/io/output_xdmf.cpp|<< k << \" 0 0  1 1 1  1 \"|<< 0 << \" 0 0  1 1 1  1 \""
  "verdict|a band's upper edge doubled in the pass test|analysis/lib/check.cpp|r.verdict = (r.value >= lo && r.value <= hi) ? \"pass\" : \"FAIL\";|r.verdict = (r.value >= lo && r.value <= 2 * hi) ? \"pass\" : \"FAIL\";"
  "verdict|a finding reproduces when any of its items is in band|analysis/lib/first_screen.cpp|if (n > 0 && in == n) return \"reproduces\";|if (n > 0 && in > 0) return \"reproduces\";"
  "fits|Eq. 34's energy per volume halved|analysis/lib/laws.cpp|double incision_rate(double phi_e, const Rock& r) { return phi_e / eps_v(r); }|double incision_rate(double phi_e, const Rock& r) { return 2 * phi_e / eps_v(r); }"
  "summaries|the impact rate per window, not per area and window|engine/run/observables.cpp|    w[Series::impacts].push_back(static_cast<double>(a.bed_impacts) * per);|    w[Series::impacts].push_back(static_cast<double>(a.bed_impacts) / span);"
  "summaries|Theta_total without the stress on the bedrock|engine/run/run.cpp|(total[i] + (column ? w[Series::bed_fluid_stress][i] : 0.0));|(total[i] + 0.0);"
  "summaries|the standard error without its 1 / sqrt(n)|engine/run/observables.cpp|    se.push_back(std::sqrt(var / (static_cast<double>(n) * (n - 1))));|    se.push_back(std::sqrt(var / (n - 1)));"
  "fits|the onset selection one point late|analysis/lib/analyze.cpp|if (sustained >= kOnsetPoints) break;|if (sustained > kOnsetPoints) break;"
  "fits|the log-log laws' weights without their standard errors|analysis/lib/laws.cpp|pb.err.push_back(pts.err[i] / pts.y[i]);  // error of ln y|pb.err.push_back(1.0 / pts.y[i]);  // error of ln y"
  "fits|the laws in sigma at the nominal, not the realised sigma|analysis/lib/analyze.cpp|q.x.push_back(r.sigma);|q.x.push_back(r.sigma_nominal);"
  "figure tables|Fig. 8's table with Q_t and its error swapped|analysis/lib/analyze.cpp|tables_.sigma0.row({ex, sigma0, s0e, qt, qte});|tables_.sigma0.row({ex, sigma0, s0e, qte, qt});"
  "figure tables|the long-term table's two incision rates swapped|analysis/lib/longterm.cpp|t << c.duration << \" \" << c.theta << \" \" << c.sigma << \" \" << cell(lv) << \" \" << cell(gv)|t << c.duration << \" \" << c.theta << \" \" << c.sigma << \" \" << cell(gv) << \" \" << cell(lv)"
  "figure tables|Fig. 9 and 15's F scaled by g|analysis/lib/analyze.cpp|tables_.cover.row({r.sigma, F, Fe, r.cover, r.cover_err});|tables_.cover.row({r.sigma, F * r.g, Fe, r.cover, r.cover_err});"
)
# the everyday suite (make test's ctest) but the seed-ensemble guard's two tests, which rerun 75
# and 150 runs (ten minutes of the two cores) and catch only what moves a seed ensemble
SUITE_EXCLUDE=${SUITE_EXCLUDE:-'Pipeline.SeedEnsembleGuard|Pipeline.GuardCatchesPhysicsChanges'}
table="| layer | planted bug | file | tests that failed | caught |\n|---|---|---|---|---|\n"
all_caught=1
for b in "${bugs[@]}"; do
  IFS='|' read -r layer what file text bug <<< "$b"
  sleep 1  # a file time of its own: the build must see the plant even within one second
  cp "$file" "$file.orig"
  python3 - "$file" "$text" "$bug" <<'PY'
import sys
path, text, bug = sys.argv[1], sys.argv[2], sys.argv[3].replace('\\n', '\n')
s = open(path).read()
if s.count(text) != 1: sys.exit("planted_bugs: '%s' is not once in %s" % (text, path))
open(path, 'w').write(s.replace(text, bug))
PY
  echo "+ [$layer: $what] cmake --build build && ctest -LE 'slurm|browser' -E '$SUITE_EXCLUDE'" >&2
  failed=""
  if ! cmake --build build -j "$(nproc)" > bug.log 2>&1; then
    failed="(the build failed)"
  else
    (cd build && env -u MAKEFLAGS ctest -j "$(nproc)" -LE 'slurm|browser' -E "$SUITE_EXCLUDE" --timeout 900 > ../ctest.log 2>&1) || true
    failed=$(sed -n '/The following tests FAILED:/,$p' ctest.log | { grep -E '^\s+[0-9]+ - ' || true; } |
             sed -E 's/^\s+[0-9]+ - ([^ ]+).*/\1/' | tr '\n' ' ')
  fi
  mv "$file.orig" "$file"
  touch "$file"  # newer than the objects built with the bug, so the next build drops it
  if [ -n "$failed" ]; then caught=yes; else caught="**no**"; all_caught=0; fi
  n=$(echo "$failed" | wc -w)
  shown=$(echo "$failed" | tr ' ' '\n' | head -6 | tr '\n' ' ')
  [ "$n" -gt 6 ] && shown="$shown… ($n in all)"
  table+="| $layer | $what | \`$file\` | ${shown:-none} | $caught |\n"
  echo "  caught by: ${failed:-nothing}" >&2
done
cmake --build build -j "$(nproc)" > /dev/null 2>&1 || true
printf "%b" "$table"
[ -n "$out" ] && printf "%b" "$table" > "$out"
[ $all_caught = 1 ]
