#!/usr/bin/env bash
# Does the suite have teeth? Plants one bug at a time in a scratch copy of the
# tree, rebuilds it and runs the everyday suite (make test's ctest), and lists
# the tests that caught each bug. On demand (make planted-bugs), not in CI: it
# takes a build and six suite runs (about 25 minutes on 2 cores).
#   tests/planted_bugs.sh SOURCE_DIR [OUT.md]
set -euo pipefail
src=$(cd "${1:?usage: planted_bugs.sh SOURCE_DIR [OUT.md]}" && pwd)
out=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git -C "$src" ls-files -z | (cd "$src" && xargs -0 cp --parents -t "$work")
cd "$work"
echo "+ cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1
cmake --build build -j "$(nproc)" >> build.log 2>&1 || { tail -30 build.log; exit 1; }

# name | file | the text | the text with the bug
bugs=(
  "a sign flip in the tangential force|engine/core/contact.hpp|const double scale = s2 > 0 ? t_over_s : 0.0;|const double scale = s2 > 0 ? -t_over_s : 0.0;"
  "a dropped factor in the drag (6 pi eta R as pi eta R)|engine/physics/step.cpp|m.drag = {6 * kPi * p.viscosity * p.radius,|m.drag = {kPi * p.viscosity * p.radius,"
  "an off-by-one slice in phi (the momentum balance's volume shares one slice up)|engine/physics/fluid_models/momentum_balance.cpp|  return k0;|  return std::min(k0 + 1, n - 1);"
  "an off-by-one slice in phi (the roughness spheres' volume one slice up)|engine/core/fluid.hpp|volume[k] += next - below;|volume[std::min(k + 1, n - 1)] += next - below;"
  "a resume from step 0 (the checkpoint never read)|engine/run/run.cpp|if (opt_.resume && !opt_.checkpoint_path.empty()) {|if (false && opt_.resume) {"
  "a kernel that returns early (the AVX-512 pair forces do nothing)|engine/physics/contacts.cpp|void pair_forces(const Model& m, State& s) {|void pair_forces(const Model& m, State& s) {\n#ifdef BEDLOAD_AVX512\n  return;\n#endif"
)
table="| planted bug | file | tests that failed | caught |\n|---|---|---|---|\n"
all_caught=1
for b in "${bugs[@]}"; do
  IFS='|' read -r what file text bug <<< "$b"
  cp "$file" "$file.orig"
  python3 - "$file" "$text" "$bug" <<'PY'
import sys
path, text, bug = sys.argv[1], sys.argv[2], sys.argv[3].replace('\\n', '\n')
s = open(path).read()
if s.count(text) != 1: sys.exit("planted_bugs: '%s' is not once in %s" % (text, path))
open(path, 'w').write(s.replace(text, bug))
PY
  echo "+ [$what] cmake --build build && ctest -LE 'slurm|browser'" >&2
  failed=""
  if ! cmake --build build -j "$(nproc)" > bug.log 2>&1; then
    failed="(the build failed)"
  else
    (cd build && env -u MAKEFLAGS ctest -j "$(nproc)" -LE 'slurm|browser' --timeout 900 > ../ctest.log 2>&1) || true
    failed=$(sed -n '/The following tests FAILED:/,$p' ctest.log | { grep -E '^\s+[0-9]+ - ' || true; } |
             sed -E 's/^\s+[0-9]+ - ([^ ]+).*/\1/' | tr '\n' ' ')
  fi
  mv "$file.orig" "$file"
  touch "$file"  # newer than the objects built with the bug, so the next build drops it
  if [ -n "$failed" ]; then caught=yes; else caught="**no**"; all_caught=0; fi
  n=$(echo "$failed" | wc -w)
  shown=$(echo "$failed" | tr ' ' '\n' | head -6 | tr '\n' ' ')
  [ "$n" -gt 6 ] && shown="$shown… ($n in all)"
  table+="| $what | \`$file\` | ${shown:-none} | $caught |\n"
  echo "  caught by: ${failed:-nothing}" >&2
done
cmake --build build -j "$(nproc)" > /dev/null 2>&1 || true
printf "%b" "$table"
[ -n "$out" ] && printf "%b" "$table" > "$out"
[ $all_caught = 1 ]
