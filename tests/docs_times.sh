#!/bin/sh
# One truth for times: the suite's times that README.md and doc/tests.md state are the newest CI
# row of doc/speed.md's table of measured figures (exit code 1 on a page that says otherwise).
#   tests/docs_times.sh SOURCE_DIR
src=${1:-.}
row=$(grep -m1 '^| CI |' "$src/doc/speed.md")
[ -n "$row" ] || { echo "doc/speed.md has no '| CI |' row"; exit 1; }
minutes() { awk -v s="$1" 'BEGIN { printf "%.1f", s / 60 }'; }
total=$(echo "$row" | sed -E 's/^\| CI \| ([0-9.]+) min.*/\1/')
test_s=$(echo "$row" | sed -E 's/.*`make test` ([0-9]+) s.*/\1/')
sanitize_s=$(echo "$row" | sed -E 's/.*`test-sanitize` ([0-9]+) s.*/\1/')
test_min=$(minutes "$test_s") sanitize_min=$(minutes "$sanitize_s")
echo "doc/speed.md, newest CI row: CI $total min, make test $test_min min, test-sanitize $sanitize_min min"
bad=0
expect() {  # file, what, stated, measured
  if [ "$3" != "$4" ]; then
    echo "$1 says $2 takes ${3:-(nothing found)} min; doc/speed.md's CI row says $4"
    bad=1
  fi
}
tests_md="$src/doc/tests.md"
expect doc/tests.md "make test-all" \
  "$(grep -m1 '^| `make test-all`' "$tests_md" | sed -E 's/.*\| ([0-9.]+) min in CI \|$/\1/')" "$total"
expect doc/tests.md "make test-sanitize" \
  "$(grep -m1 '^| `make test-sanitize`' "$tests_md" | sed -E 's/.*\| ([0-9.]+) min in CI \|$/\1/')" \
  "$sanitize_min"
expect doc/tests.md "make test" \
  "$(grep -m1 '^| `make test`' "$tests_md" | sed -E 's/.*\| ([0-9.]+) min in CI.*/\1/')" "$test_min"
for stated in $(grep -oE '`make test`[^|]*about [0-9.]+ min' "$src/README.md" | grep -oE '[0-9.]+ min' |
  sed 's/ min//'); do
  expect README.md "make test" "$stated" "$test_min"
done
expect README.md "make test (its table)" \
  "$(grep -m1 '^| `make test` |' "$src/README.md" | sed -E 's/.*\| about ([0-9.]+) min[^|]*\|$/\1/')" "$test_min"
readme_count=$(grep -cE '`make test`[^|]*about [0-9.]+ min' "$src/README.md")
[ "$readme_count" -ge 1 ] || { echo "README.md states no time for make test"; bad=1; }
[ $bad = 0 ] && echo "README.md and doc/tests.md agree with it"
exit $bad
