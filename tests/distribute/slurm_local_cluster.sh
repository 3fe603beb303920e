#!/usr/bin/env bash
# The distributed bake on a real Slurm cluster of one node, on localhost: munged, slurmctld and
# slurmd started as background processes from a generated slurm.conf in a temporary folder
# (nothing under /etc or /run is touched; the daemons are stopped and the folder removed on
# exit), scripts/slurm/bake.sbatch submitted for the sample level with 2 shards, and the level
# compared byte for byte with the single-process bake. When a daemon cannot start, the test
# fails with that daemon's own log; it never skips.
#   tests/distribute/slurm_local_cluster.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done

tmp=$(mktemp -d /tmp/glim-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap cleanup EXIT
show_logs() {
  for f in "$tmp"/log/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f" >&2
    tail -n 40 "$f" >&2
  done
}

mkdir -p "$tmp"/{munge,state,spool,log,run,bake}
chmod 700 "$tmp/munge"
# munge: a key of our own and a socket in the temporary folder.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --force --key-file="$tmp/munge/munge.key" --socket="$socket" --pid-file="$tmp/run/munged.pid" \
  --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/munged.seed" ||
  { show_logs; fail "munged did not start"; }
for _ in $(seq 50); do [ -f "$tmp/run/munged.pid" ] && break; sleep 0.1; done
[ -f "$tmp/run/munged.pid" ] || { show_logs; fail "munged wrote no pid file"; }
pids+=("$(cat "$tmp/run/munged.pid")")

host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
# Ports: a free pair above 20000, so that a system Slurm (if any) is left alone.
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("",0)); print(s.getsockname()[1])' 2>/dev/null || echo 26817)
cat >"$tmp/slurm.conf" <<CONF
ClusterName=glimtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=glim Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
CONF
export SLURM_CONF="$tmp/slurm.conf"

slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/log/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >>"$tmp/log/slurmd.out.log" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 120); do
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || { show_logs; fail "a Slurm daemon exited (pid $p)"; }; done
  state=$(sinfo -h -o %t 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || { show_logs; fail "the node did not come up idle (sinfo: '${state:-no answer}')"; }
echo "slurm: node $host idle ($cpus CPUs)"

# The sample level, baked once locally without the protocol, and by the sbatch script.
"$bin/glim-make-sample" courtyard -o "$tmp/bake/sample" >/dev/null || fail "glim-make-sample failed"
opts=(--quality draft --texels-per-meter 2 --bounces 1)
"$bin/glimcook" bake "$tmp/bake/sample/courtyard.gltf" -o "$tmp/bake/local.glim" "${opts[@]}" >"$tmp/log/local-bake.log" 2>&1 ||
  { tail "$tmp/log/local-bake.log" >&2; fail "local bake failed"; }
export GLIMCOOK="$bin/glimcook"
sbatch --wait --ntasks=2 --output="$tmp/log/job.log" --chdir="$tmp" \
  "$src/scripts/slurm/bake.sbatch" "$tmp/bake/sample/courtyard.gltf" "$tmp/bake/slurm.glim" "$tmp/bake/work" "${opts[@]}"
rc=$?
cat "$tmp/log/job.log"
[ $rc -eq 0 ] || { show_logs; fail "the sbatch job failed (exit $rc)"; }
steps=$(grep -c "^glim-bake: step" "$tmp/log/job.log")
[ "$steps" -ge 3 ] || fail "the job ran $steps steps"
cmp "$tmp/bake/local.glim" "$tmp/bake/slurm.glim" || fail "the Slurm bake differs from the local bake"
echo "PASS: Slurm bake with 2 shards ($steps steps) is byte-identical to the local bake ($(stat -c %s "$tmp/bake/slurm.glim") bytes)"

# The job-array form: an array per step, its merge afterok, each merge submitting the next step.
(cd "$tmp" && bash "$src/scripts/slurm/array/submit.sh" 2 "$tmp/bake/sample/courtyard.gltf" "$tmp/bake/array.glim" \
  "$tmp/bake/work-array" "${opts[@]}") || { show_logs; fail "scripts/slurm/array/submit.sh failed"; }
next=""
for _ in $(seq 1800); do
  next=$("$bin/glimcook" shard next "$tmp/bake/work-array" 2>/dev/null)
  [ "$next" = done ] && break
  if [ -z "$(squeue -h -o %i 2>/dev/null)" ]; then
    sleep 2  # the last merge may be writing the state
    next=$("$bin/glimcook" shard next "$tmp/bake/work-array" 2>/dev/null)
    [ "$next" = done ] && break
    cat "$tmp"/slurm-*.out 2>/dev/null | tail -n 30 >&2
    show_logs
    fail "no job left in the queue and the array bake is not done (next step: $next)"
  fi
  sleep 1
done
[ "$next" = done ] || fail "the job-array bake did not finish (next step: $next)"
cmp "$tmp/bake/local.glim" "$tmp/bake/array.glim" || fail "the job-array bake differs from the local bake"
echo "PASS: Slurm job-array bake with 2 shards (afterok merges) is byte-identical to the local bake"
