#!/bin/bash
# Writes (and with --submit, submits) a Slurm job array that runs every run of
# an expanded study, one array task per run, for clusters where no make
# process may stay alive on the login node.
#
#   make -f pipeline/run_study.mk STUDY=NAME OUT=out points    # expand only: out/NAME/points.mk
#   pipeline/slurm/array.sh out/NAME [--bedload build/engine/bedload] [--max-parallel N]
#                           [--submit [SBATCH_ARGS...]]
#   ... when the array is done:
#   make study-NAME                                             # nothing reruns: fits and tables
#
# The array file is out/NAME/slurm/array.sbatch, its run list out/NAME/slurm/runs.txt
# (one "manifest output" line per run, in points.mk order); each task's log is
# out/NAME/slurm/<job>_<task>.log. Tasks run with --resume, so resubmitting
# the array after a time limit or a node failure continues the unfinished runs
# and redoes nothing: a finished run's task exits at once.
set -euo pipefail
study_dir=${1:?usage: array.sh STUDY_DIR [--bedload PATH] [--max-parallel N] [--submit [SBATCH_ARGS...]]}
shift
bedload=build/engine/bedload
max_parallel=""
submit=0
while [ $# -gt 0 ]; do
  case $1 in
    --bedload) bedload=$2; shift 2 ;;
    --max-parallel) max_parallel="%$2"; shift 2 ;;
    --submit) submit=1; shift; break ;;
    *) echo "array.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
points=$study_dir/points.mk
[ -f "$points" ] || { echo "array.sh: $points not found: expand the study first (make -f pipeline/run_study.mk STUDY=NAME OUT=... points)" >&2; exit 2; }
[ -x "$bedload" ] || { echo "array.sh: engine $bedload not found or not executable (--bedload PATH)" >&2; exit 2; }
bedload=$(realpath "$bedload")
mkdir -p "$study_dir/slurm"
list=$study_dir/slurm/runs.txt
# the run rules of points.mk: "<tab>$(SUBMIT) $(BEDLOAD) run MANIFEST --out FILE.h5 ..."
sed -n -E 's/^\t.*\$\(BEDLOAD\) run ([^ ]+) --out ([^ ]+).*/\1 \2/p' "$points" > "$list"
n=$(wc -l < "$list")
[ "$n" -gt 0 ] || { echo "array.sh: no runs found in $points" >&2; exit 2; }
job=$study_dir/slurm/array.sbatch
cat > "$job" << JOB
#!/bin/bash
#SBATCH --job-name=bedload-$(basename "$study_dir")
#SBATCH --array=0-$((n - 1))$max_parallel
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=$(realpath "$study_dir")/slurm/%A_%a.log
# written by pipeline/slurm/array.sh from $points: $n runs, one core each
set -euo pipefail
cd $(pwd)
line=\$(sed -n "\$((SLURM_ARRAY_TASK_ID + 1))p" $(realpath "$list"))
manifest=\${line%% *}
out=\${line##* }
summary=\${out%.h5}.summary.json
# finished and newer than its manifest: nothing to do (as make would decide)
if [ -f "\$summary" ] && [ "\$summary" -nt "\$manifest" ]; then
  echo "\$summary is up to date"
  exit 0
fi
exec $bedload run "\$manifest" --out "\$out" --quiet --resume
JOB
echo "array.sh: $n runs -> $job"
if [ $submit = 1 ]; then
  sbatch "$@" "$job"
else
  echo "submit with: sbatch $job   (then make study-NAME to fit)"
fi
