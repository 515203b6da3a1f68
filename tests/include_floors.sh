#!/bin/sh
# Includes follow the floors (engine/README.md, analysis/README.md): a file
# includes its own folder's files and those of lower floors, never a higher
# one. Prints every include that runs back up; exits 1 if there is one.
set -eu
src=${1:?usage: include_floors.sh SOURCE_DIR}
cd "$src"
floor() {
  case $1 in
    core) echo 1 ;; physics) echo 2 ;; setup) echo 3 ;; run) echo 4 ;; io) echo 5 ;; cli) echo 6 ;;
    *) echo 0 ;;
  esac
}
bad=0; n=0
for f in $(find engine -name '*.cpp' -o -name '*.hpp' | sort); do
  own=$(echo "$f" | cut -d/ -f2); own_floor=$(floor "$own")
  for inc in $(sed -n 's/^#include "\([a-z_]*\)\/.*"/\1/p' "$f"); do
    n=$((n + 1))
    [ "$inc" = "$own" ] && continue
    if [ "$(floor "$inc")" -ge "$own_floor" ]; then
      echo "back up: $f includes $inc/ (floor $(floor "$inc") over $own_floor)"; bad=1
    fi
  done
done
# the analysis: lib/ sees the engine's core/ only; tools/ also io/h5_file.hpp; neither any other engine floor
for f in $(find analysis -name '*.cpp' -o -name '*.hpp' | sort); do
  part=$(echo "$f" | cut -d/ -f2)
  for inc in $(sed -n 's/^#include "\([a-z_]*\/[a-z_0-9.]*\)"/\1/p' "$f"); do
    n=$((n + 1))
    case "$part:$inc" in
      lib:lib/* | lib:core/* | tools:lib/* | tools:tools/* | tools:core/* | tools:io/h5_file.hpp) ;;
      *) echo "outside its room: $f includes $inc"; bad=1 ;;
    esac
  done
done
echo "$n includes read"
[ $bad -eq 0 ] && echo "PASS: every include follows the floors"
exit $bad
