#!/bin/bash
# The Makefile's order on a machine without the packages: apt-get, dpkg-query,
# cmake, ctest and rm are shimmed on PATH so that every package looks missing,
# an "install" takes a few seconds and each step is logged. Then
#   make test        nothing configures, compiles or tests while a package
#                    install runs, and no two installs overlap (the dpkg lock);
#   make test test-sanitize   the same, the two goals one after the other;
#   make clean all   the clean ends before anything else begins.
# The shims only log: no package is installed and nothing is compiled, so the
# makes end in an error after the steps checked here (their exit is ignored).
# usage: make_order.sh SOURCE_DIR
set -u
src=$(cd "${1:?usage: make_order.sh SOURCE_DIR}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shims=$work/shims log=$work/log
mkdir -p "$shims"
export ORDER_LOG=$log ORDER_SLEEP=${ORDER_SLEEP:-2}

# every package is missing; the install takes ORDER_SLEEP seconds
printf '#!/bin/sh\nexit 1\n' > "$shims/dpkg-query"
cat > "$shims/apt-get" <<'SH'
#!/bin/sh
echo "begin apt-get $*" >> "$ORDER_LOG"; sleep "$ORDER_SLEEP"; echo "end apt-get" >> "$ORDER_LOG"
SH
# root, as in CI (the Makefile installs only as root)
cat > "$shims/id" <<'SH'
#!/bin/sh
[ "$1" = "-u" ] && { echo 0; exit 0; }; exec /usr/bin/id "$@"
SH
# configure writes a cache; a build needs one (a clean running beside it removes it)
cat > "$shims/cmake" <<'SH'
#!/bin/sh
echo "point cmake $*" >> "$ORDER_LOG"
case " $* " in
  *" --build "*) [ -f "$2/CMakeCache.txt" ] || echo "point ERROR: build of $2 without its configure" >> "$ORDER_LOG";;
  *" -B "*) b=; while [ $# -gt 0 ]; do [ "$1" = -B ] && b=$2; shift; done; mkdir -p "$b" && : > "$b/CMakeCache.txt";;
esac
sleep 1
SH
printf '#!/bin/sh\necho "point ctest $*" >> "$ORDER_LOG"\n' > "$shims/ctest"
# a slow rm, so that a step beside it shows
cat > "$shims/rm" <<'SH'
#!/bin/sh
echo "begin rm $*" >> "$ORDER_LOG"; sleep 1; /bin/rm "$@"; echo "end rm" >> "$ORDER_LOG"
SH
chmod +x "$shims"/*

# nothing before the first install has ended, nothing while an install or a
# clean runs, no install inside another
check() {
  awk -v what="$1" '
    /^begin / { if (open != "") { print "FAIL (" what "): \"" substr($0, 7) "\" began while \"" open "\" ran"; bad = 1 }
                open = substr($0, 7); next }
    /^end /   { if (open ~ /^apt-get install/) installed = 1; open = ""; next }
    /^point / { if ($2 == "ERROR:") { print "FAIL (" what "): " substr($0, 7); bad = 1 }
                else if (open != "") { print "FAIL (" what "): \"" substr($0, 7) "\" ran while \"" open "\" ran"; bad = 1 }
                else if (!installed) { print "FAIL (" what "): \"" substr($0, 7) "\" ran before any package was installed"; bad = 1 }
                n++ }
    END { if (n == 0) { print "FAIL (" what "): no step ran at all"; bad = 1 } exit bad }' "$log"
}

fail=0
run() {  # run NAME GOALS...: make with the shims on PATH, then the check
  local name=$1; shift
  : > "$log"
  (cd "$src" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u BEDLOAD_MAKE_INNER PATH="$shims:$PATH" \
     make --no-print-directory BUILD="$work/build" ASAN_BUILD="$work/asan" BENCH_BUILD="$work/bench" \
     OUT="$work/out" JOBS=4 "$@" > "$work/$name.out" 2>&1)
  echo "== make $* (log of the shimmed steps):"; sed 's/^/  /' "$log"
  check "make $*" || { fail=1; echo "  make's output:"; tail -20 "$work/$name.out" | sed 's/^/  | /'; }
}

run test test
# two goals: the second (its own install, configure and tests) after the first
run two_goals test test-sanitize
# the build folder exists before the clean, as after an earlier make
mkdir -p "$work/build" && : > "$work/build/CMakeCache.txt"
run clean_all clean all
grep -q "^begin rm -rf $work/build" "$log" || { echo "FAIL (make clean all): the clean did not run"; fail=1; }

[ $fail = 0 ] && echo PASS
exit $fail
