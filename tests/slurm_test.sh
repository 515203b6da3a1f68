#!/bin/bash
# The pipeline on a real (single-node) Slurm cluster: starts one on localhost
# (pipeline/slurm/cluster.sh), runs the quick study three ways, locally, with
# SUBMIT=srun through make, and as a job array (pipeline/slurm/array.sh),
# checks the summaries are bit-identical (wall-clock fields and paths aside),
# and stops only the daemons it started. Prints the wall time of each route.
# usage: slurm_test.sh SOURCE_DIR BUILD_DIR      (needs root; exit 77: skipped)
set -euo pipefail
src=$1 build=$(realpath "$2")
[ "$(id -u)" = 0 ] || { echo "SKIPPED: needs root to start slurmd"; exit 77; }
work=$(mktemp -d /tmp/bedload-slurm.XXXXXX)
chmod 755 "$work"  # munged runs as the munge user and must reach its folder
cluster=$work/cluster
cd "$src"
cleanup() { pipeline/slurm/cluster.sh stop "$cluster" || true; rm -rf "$work"; }
trap cleanup EXIT
# a port pair of our own, so a second test or a real slurmd on 6817 does not clash
export SLURM_PORT=$((20000 + $$ % 20000))
pipeline/slurm/cluster.sh start "$cluster"
export SLURM_CONF=$cluster/slurm.conf

study() {  # OUT [make args...]
  local out=$1; shift
  make --no-print-directory -f pipeline/run_study.mk STUDY=quick OUT="$out" BUILD="$build" -j2 "$@"
}
seconds() { date +%s.%N; }
untimed() { sed -E '/"(wall_s|ns_per_particle_step|started_utc|finished_utc|resumed_from_step|output_h5|manifest_path|host)"/d' "$1"; }

t0=$(seconds); study "$work/local" runs > "$work/local.log" 2>&1; t1=$(seconds)
# as README says: make inside an allocation, every run a job step on one core
salloc -N1 -n2 -c1 --quiet make --no-print-directory -f pipeline/run_study.mk STUDY=quick OUT="$work/srun" \
  BUILD="$build" -j2 runs SUBMIT='srun -n1 -c1 --exact --quiet' > "$work/srun.log" 2>&1 || { cat "$work/srun.log"; exit 1; }
t2=$(seconds)
grep -q "srun -n1 -c1 --exact --quiet $build/engine/bedload run" "$work/srun.log" || { echo "FAIL: make did not run through srun"; cat "$work/srun.log"; exit 1; }
study "$work/array" points > /dev/null
pipeline/slurm/array.sh "$work/array/quick" --bedload "$build/engine/bedload" --submit --wait --quiet
t3=$(seconds)
# after the array, make has nothing left to run
study "$work/array" runs > "$work/array-make.log" 2>&1
if grep -q "engine/bedload run" "$work/array-make.log"; then echo "FAIL: make reran runs the array had done"; cat "$work/array-make.log"; exit 1; fi

n=0
for f in "$work"/local/quick/runs/*.summary.json; do
  b=$(basename "$f")
  for route in srun array; do
    g=$work/$route/quick/runs/$b
    [ -f "$g" ] || { echo "FAIL: $route route: $b missing"; exit 1; }
    untimed "$f" > "$work/a"; untimed "$g" > "$work/b"
    cmp -s "$work/a" "$work/b" || { echo "FAIL: $route route: $b differs from the local run"; diff "$work/a" "$work/b" | head; exit 1; }
  done
  n=$((n + 1))
done
# the error path: a failing step's exit code reaches make
set +e
srun -n1 -c1 --quiet sh -c 'exit 3'; rc=$?
set -e
[ $rc = 3 ] || { echo "FAIL: srun returned $rc for a step that exited 3"; exit 1; }
printf 'quick study (%d runs), wall time: local %.1f s, make SUBMIT=srun in salloc %.1f s, job array %.1f s\n' \
  "$n" "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)" "$(echo "$t3 - $t2" | bc)"
echo "PASS: $n summaries bit-identical through srun and the job array"
