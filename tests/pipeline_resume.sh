#!/bin/bash
# An interrupted study resumes: Ctrl-C (SIGINT to the whole make) in the
# middle of the runs, then make again: finished runs are kept, interrupted ones
# resume from their checkpoints, and every summary equals the one of an
# uninterrupted sweep (wall-clock fields aside). Then: a fit refuses runs made
# by engines of different physics.
# usage: pipeline_resume.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"
study() { make --no-print-directory -f pipeline/run_study.mk STUDY=tiny STUDY_FILE=tests/cases/study_tiny.json \
            OUT="$1" BUILD="$build" -j2 runs "$@"; }
untimed() { sed -E '/"(wall_s|ns_per_particle_step|started_utc|finished_utc|resumed_from_step|output_h5|manifest_path)"/d' "$1"; }

study "$work/ref" > "$work/ref.log" 2>&1 || { cat "$work/ref.log"; exit 1; }

# start, interrupt after a while, as a user's Ctrl-C does (the whole process group)
set +e
setsid sh -c "cd '$src' && exec make --no-print-directory -f pipeline/run_study.mk STUDY=tiny STUDY_FILE=tests/cases/study_tiny.json OUT='$work/cut' BUILD='$build' -j2 runs" > "$work/cut.log" 2>&1 &
pid=$!
sleep 1.2
kill -INT -- -"$pid"
wait $pid
set -e
echo "after the interrupt:"; ls "$work/cut/tiny/runs" | sed 's/^/  /'
partial=$(ls "$work/cut/tiny/runs" | grep -c 'partial.summary.json' || true)
ckpt=$(ls "$work/cut/tiny/runs" | grep -c '\.checkpoint$' || true)
echo "interrupted runs: $partial partial summaries, $ckpt checkpoints"
[ "$ckpt" -ge 1 ] || { echo "FAIL: no checkpoint after the interrupt"; cat "$work/cut.log"; exit 1; }

study "$work/cut" > "$work/resume.log" 2>&1 || { cat "$work/resume.log"; exit 1; }
# a resume that quietly restarted from step 0 gives the same bits: the runs that left a
# checkpoint must say they resumed from it
resumed=$(grep -lE '"resumed_from_step": [1-9]' "$work"/cut/tiny/runs/*.summary.json | wc -l)
echo "runs that resumed from their checkpoint: $resumed (checkpoints left: $ckpt)"
[ "$resumed" -ge "$ckpt" ] || { echo "FAIL: $ckpt checkpoints, $resumed runs resumed"; exit 1; }
for f in "$work"/ref/tiny/runs/*.summary.json; do
  g="$work/cut/tiny/runs/$(basename "$f")"
  [ -f "$g" ] || { echo "FAIL: $g missing after the resume"; exit 1; }
  untimed "$f" > "$work/a"; untimed "$g" > "$work/b"
  cmp -s "$work/a" "$work/b" || { echo "FAIL: $(basename "$f") differs from the uninterrupted sweep"; diff "$work/a" "$work/b" | head; exit 1; }
done
left=$(ls "$work/cut/tiny/runs" | grep -c -E 'partial|checkpoint' || true)
[ "$left" -eq 0 ] || { echo "FAIL: partial results or checkpoints left after the resume"; ls "$work/cut/tiny/runs"; exit 1; }
echo "resumed sweep equals the uninterrupted one ($(ls "$work"/ref/tiny/runs/*.summary.json | wc -l) runs)"

# mixed physics: one summary stamped by another engine
mkdir "$work/mixed"
cp "$work"/ref/tiny/runs/*.summary.json "$work/mixed/"
first=$(ls "$work"/mixed/*.summary.json | head -1)
sed -i -E 's/"physics": "[0-9a-f]+"/"physics": "000000000000"/' "$first"
set +e
"$build/analysis/bedload-fit" "$work/mixed" --out "$work/mixed/fits.json" > "$work/mixed.log" 2>&1
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "different physics" "$work/mixed.log" || { echo "FAIL: a fit mixed two physics versions (rc $rc)"; cat "$work/mixed.log"; exit 1; }
[ ! -f "$work/mixed/fits.json" ] || { echo "FAIL: fits.json written from mixed runs"; exit 1; }
echo "a fit over mixed physics versions is refused: $(grep -m1 'different physics' "$work/mixed.log")"
echo PASS
