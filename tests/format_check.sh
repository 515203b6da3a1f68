#!/bin/sh
# The project's format (doc/tests.md, "Format"): every C++ file within 100
# columns (.clang-format), and every figure script opening with a comment that
# says what it draws. Prints each offender; exits 1 if there is one.
set -eu
cd "${1:?usage: format_check.sh SOURCE_DIR}"
bad=0
long=$(find engine analysis bench tests -name '*.cpp' -o -name '*.hpp' | grep -v node_modules | sort |
       xargs awk 'length > 100 {print FILENAME ":" FNR ": " length " columns"}')
if [ -n "$long" ]; then echo "$long"; bad=1; fi
for f in figures/*.gp; do
  head -1 "$f" | grep -q '^# ..' || { echo "$f: does not open with what it draws"; bad=1; }
done
[ $bad -eq 0 ] && echo "PASS: C++ within 100 columns, every figure script says what it draws"
exit $bad
