#!/bin/bash
# A single-node Slurm cluster on localhost, for testing the pipeline's Slurm
# routes on one machine (Debian 12: slurm-wlm, slurmctld, slurmd, munge,
# slurm-client). Everything it writes lives in DIR; nothing goes into /etc.
#
#   pipeline/slurm/cluster.sh start DIR   # writes DIR/slurm.conf, starts munged, slurmctld, slurmd
#   pipeline/slurm/cluster.sh stop DIR    # stops the daemons it started, by their pid files
#   pipeline/slurm/cluster.sh status DIR
#
# Then: export SLURM_CONF=DIR/slurm.conf and use srun, sbatch, sinfo as on a
# real cluster. Needs root (slurmd runs jobs as their user). Ports: SLURM_PORT
# (default 16817) and SLURM_PORT + 1.
set -euo pipefail
cmd=${1:?usage: cluster.sh start|stop|status DIR}
dir=$(realpath -m "${2:?usage: cluster.sh start|stop|status DIR}")
port=${SLURM_PORT:-16817}
export SLURM_CONF=$dir/slurm.conf

say() { echo "cluster.sh: $*"; }

stop_pid() {  # stop the daemon whose pid file is $1 (only if it is still that program)
  local f=$1 name=$2
  [ -f "$f" ] || return 0
  local pid
  pid=$(cat "$f")
  if [ -n "$pid" ] && kill -0 "$pid" 2> /dev/null && grep -q "$name" "/proc/$pid/comm" 2> /dev/null; then
    kill "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2> /dev/null && kill -9 "$pid"
    say "stopped $name (pid $pid)"
  fi
  rm -f "$f"
}

case $cmd in
start)
  [ "$(id -u)" = 0 ] || { say "needs root (slurmd starts jobs as their users)"; exit 1; }
  for p in munged slurmctld slurmd srun sbatch sinfo; do
    command -v $p > /dev/null || { say "$p not found: apt-get install -y --no-install-recommends slurm-wlm slurmctld slurmd munge slurm-client"; exit 1; }
  done
  mkdir -p "$dir"/{state,spool,log,munge,munge-run}
  # munge: its own key and socket in DIR, run as the munge user
  if [ ! -f "$dir/munge/munge.key" ]; then
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  fi
  chown -R munge:munge "$dir/munge" "$dir/munge-run"
  chmod 700 "$dir/munge"
  chmod 755 "$dir/munge-run"  # munged wants its socket's folder open to all (clients connect there)
  chmod 400 "$dir/munge/munge.key"
  mkdir -p /run/munge && chown munge:munge /run/munge
  chmod a+x "$dir"
  runuser -u munge -- test -x "$dir/munge-run" || { say "$dir must be reachable by the munge user (chmod a+x its parent folders)"; exit 1; }
  runuser -u munge -- munged --socket="$dir/munge-run/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge-run/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
  # the node as slurmd sees it (real CPU count, sockets, cores, memory)
  node=$(slurmd -C | head -1 | sed -E 's/^NodeName=[^ ]+/NodeName=localhost NodeAddr=127.0.0.1/; s/RealMemory=[0-9]+//')
  sed -e "s|@DIR@|$dir|g" -e "s|@PORT@|$port|g" -e "s|@PORT1@|$((port + 1))|g" -e "s|@NODE@|$node|" \
    "$(dirname "$0")/slurm.conf.in" > "$SLURM_CONF"
  slurmctld -i
  slurmd -N localhost
  for _ in $(seq 100); do
    if sinfo -h -o %T 2> /dev/null | grep -q -E '^idle'; then
      say "up: $(sinfo -h -o '%P %D %c %T') (SLURM_CONF=$SLURM_CONF)"
      exit 0
    fi
    sleep 0.2
  done
  say "the node did not come up; logs in $dir/log"
  tail -5 "$dir"/log/*.log
  exit 1
  ;;
stop)
  stop_pid "$dir/slurmd.pid" slurmd
  stop_pid "$dir/slurmctld.pid" slurmctld
  stop_pid "$dir/munge-run/munged.pid" munged
  ;;
status)
  for f in slurmd.pid slurmctld.pid munge-run/munged.pid; do
    if [ -f "$dir/$f" ] && kill -0 "$(cat "$dir/$f")" 2> /dev/null; then echo "$f: running ($(cat "$dir/$f"))"; else echo "$f: not running"; fi
  done
  sinfo 2> /dev/null || true
  ;;
*)
  say "unknown command $cmd (start, stop or status)"; exit 2
  ;;
esac
