#!/usr/bin/env bash
# slurm_farm.sh HOLLOW SCENE OUTDIR: a single-node Slurm cluster (munged, slurmctld and slurmd from the
# Debian packages, with a generated slurm.conf, all in OUTDIR) runs tools/slurm/submit.sh: a 4-shard CPU
# render merged by the dependent merge job is bit-identical to one uninterrupted render; and with one
# array task requeued mid-render (scontrol requeue: killed, queued again, resumed from its film) the
# merged image is still the same. Skips (exit 77) where Slurm cannot start, except in CI (CI set).
set -u
. "$(dirname "$0")/common.sh"
hollow=$1
scene=$2
out=$(mkdir -p "$3" && cd "$3" && pwd)
tools=$(cd "$(dirname "$0")/../../tools/slurm" && pwd)
fresh_dir "$out"
skip() {
  if [ -n "${CI:-}" ]; then fail "Slurm must run in CI: $*"; fi
  echo "SKIP: $*"
  exit 77
}
for d in munged slurmctld slurmd sbatch scontrol squeue; do
  command -v $d >/dev/null || skip "$d not installed (Debian: apt-get install slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "the test cluster's daemons run as root"

# munge with its own key and socket, so that a munge already on the machine is not disturbed.
dd if=/dev/urandom of="$out/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$out/munge.key"
munged --force --socket="$out/munge.sock" --key-file="$out/munge.key" --pid-file="$out/munged.pid" \
  --log-file="$out/munged.log" --seed-file="$out/munge.seed" || skip "munged did not start: $(cat "$out/munged.log" 2>/dev/null)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  [ -s "$out/munged.pid" ] && kill "$(cat "$out/munged.pid")" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT
host=$(hostname -s)  # the daemons talk over 127.0.0.1: no name resolution needed
port=$((20000 + RANDOM % 20000))
mkdir -p "$out/state" "$out/spool"
cat >"$out/slurm.conf" <<CONF
ClusterName=hollowtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$out/munge.sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$out/state
SlurmdSpoolDir=$out/spool
SlurmctldPidFile=$out/slurmctld.pid
SlurmdPidFile=$out/slurmd.pid
SlurmctldLogFile=$out/slurmctld.log
SlurmdLogFile=$out/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
KillWait=10
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$out/slurm.conf"
slurmctld -D -c >"$out/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D >"$out/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %t 2>/dev/null | grep -q idle ||
  skip "the node did not come up: $(tail -3 "$out/slurmctld.log" "$out/slurmd.log" 2>/dev/null)"

# Waits for job $1 to leave the queue; fails after $2 seconds.
wait_job() {
  for _ in $(seq $(($2 * 2))); do
    state=$(scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' ')
    case $state in *PENDING* | *RUNNING* | *REQUEUED* | *CONFIGURING* | *COMPLETING* | "") sleep 0.5 ;; *) echo "$state"; return ;; esac
  done
  echo "TIMEOUT"
}
render=(--backend cpu --res 48x48 --max-depth 6 --seed 3)

# 1. Four shards, merged, against one uninterrupted render.
"$hollow" render "$scene" "${render[@]}" --spp 16 --out "$out/whole.exr" --quiet 2>/dev/null || fail "uninterrupted render"
ids=$("$tools/submit.sh" "$scene" --spp 16 --shards 4 --out-dir "$out/farm" --hollow "$hollow" --render "${render[*]}") ||
  fail "submit.sh"
echo "$ids"
merge=$(echo "$ids" | sed -n 's/.*merge job \([0-9]*\).*/\1/p')
state=$(wait_job "$merge" 300)
[ "$state" = "COMPLETED " ] || { cat "$out"/farm/logs/*.log; fail "merge job ended $state"; }
cmp "$out/farm/cornell-box.exr" "$out/whole.exr" || fail "the merged image differs from the uninterrupted render"
[ -s "$out/farm/cornell-box.png" ] && [ -s "$out/farm/cornell-box.film" ] || fail "no PNG or merged film"

# 2. The same with one task requeued mid-render: long enough shards, their films copied every 0.2 s.
"$hollow" render "$scene" "${render[@]}" --spp 2400 --out "$out/long.exr" --quiet 2>/dev/null || fail "long render"
ids=$("$tools/submit.sh" "$scene" --spp 2400 --shards 4 --out-dir "$out/requeue" --hollow "$hollow" \
  --render "${render[*]}" --checkpoint-every 0.2) || fail "submit.sh (requeue)"
array=$(echo "$ids" | sed -n 's/array job \([0-9]*\).*/\1/p')
merge=$(echo "$ids" | sed -n 's/.*merge job \([0-9]*\).*/\1/p')
for _ in $(seq 600); do
  [ -s "$out/requeue/shard-1.film" ] && break
  sleep 0.1
done
[ -s "$out/requeue/shard-1.film" ] || fail "shard 1 wrote no film copy within 60 s"
[ -e "$out/requeue/shard-1.done" ] && fail "shard 1 finished before it could be requeued: make the test's shards longer"
scontrol requeue "${array}_1" || fail "scontrol requeue ${array}_1"
# Slurm holds a requeued job back for a while (Reason=BeginTime); the test need not wait for that.
for _ in $(seq 100); do
  scontrol show job "${array}_1" | grep -q "JobState=PENDING" && break
  sleep 0.1
done
scontrol update JobId="${array}_1" StartTime=now || fail "could not release the requeued task"
state=$(wait_job "$merge" 600)
[ "$state" = "COMPLETED " ] || { cat "$out"/requeue/logs/*.log; fail "merge job after the requeue ended $state"; }
grep -q "resuming" "$out/requeue/logs/shard-1.log" || { cat "$out/requeue/logs/shard-1.log"; fail "shard 1 did not resume"; }
cmp "$out/requeue/cornell-box.exr" "$out/long.exr" || fail "the merged image after a requeue differs from the uninterrupted render"
echo "ok: 4 shards merged equal one render; with shard 1 requeued mid-render and resumed, too"
