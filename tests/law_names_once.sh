#!/bin/sh
# A law's name is written once, in the law table (analysis/lib/law_registry.cpp): the analysis
# and the engine name a law through the table (law_name(LawId::...)), so a renamed law cannot
# leave a stale copy that fails silently. Exit 1 naming each law written as a string literal more
# than once outside the table (the bands and the tests name laws as data, and are not counted).
root=${1:-.}
cd "$root" || exit 2
names=$(grep -o 'LawId::[a-z0-9_]*, "[^"]*"' analysis/lib/law_registry.cpp | sed 's/.*, "\(.*\)"/\1/')
[ -n "$names" ] || { echo "no law names found in analysis/lib/law_registry.cpp"; exit 1; }
bad=0 n=0
for name in $names; do
  n=$((n + 1))
  hits=$(grep -rnF "\"$name\"" analysis engine --include='*.cpp' --include='*.hpp' |
         grep -v '^analysis/lib/law_registry.cpp:')
  count=$(printf '%s' "$hits" | grep -c .)
  if [ "$count" -gt 1 ]; then
    printf '%s is written %s times outside the law table:\n%s\n' "$name" "$count" "$hits"
    bad=1
  fi
done
[ $bad = 0 ] && echo "$n law names, each written at most once outside the law table"
exit $bad
