#!/usr/bin/env bash
# A figure's sweep on a real Slurm cluster (issue 18): starts a one-node
# cluster on this machine (Debian's munge, slurmctld and slurmd, installed by
# `make deps`; root), submits two runs of Fig. 4's smoke tier through
# `make fig4 SCHEDULER=slurm` with a two-minute time limit, and checks that
#   - every run finishes, each task requeued at least once: Slurm's warning
#     before the limit makes softpair checkpoint, the task requeues and resumes;
#   - the series equal a local sweep's bit for bit;
#   - `make fig4` afterwards runs nothing.
# usage: slurm.sh SOURCE_DIR BUILD_DIR. About 6 minutes.
set -u
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
sp="$build/softpair"
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr
for exe in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$exe" > /dev/null || { echo "FAIL: $exe not found: run 'make deps' (Debian: munge slurmctld slurmd slurm-client)"; exit 1; }
done
[ "$(id -u)" = 0 ] || { echo "FAIL: the one-node cluster needs root (slurmd starts jobs as their user)"; exit 1; }

# A short path: the munge socket's name must fit a unix socket address.
work=$(mktemp -d /tmp/sp-slurm.XXXXXX)
cleanup() {
  for p in slurmd slurmctld munge/munged; do [ -f "$work/$p.pid" ] && kill "$(cat "$work/$p.pid")" 2> /dev/null; done
  sleep 1
  for p in slurmd slurmctld munge/munged; do [ -f "$work/$p.pid" ] && kill -9 "$(cat "$work/$p.pid")" 2> /dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work"/{munge,state,spool,log}
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" ||
  { echo "FAIL: munged did not start"; exit 1; }

# Ports nobody listens on (a cluster already on the machine keeps its own).
used=$(ss -Htln 2> /dev/null | awk '{print $4}' | sed 's/.*://')
port=$((20000 + RANDOM % 20000))
while echo "$used" | grep -qx "$port\|$((port + 1))"; do port=$((port + 2)); done
host=$(hostname -s)
# cred_expire: how long a requeued job waits before it may start again
# (slurm.conf(5), AuthInfo; default 120 s).
cat > "$work/slurm.conf" << EOF
ClusterName=softpair-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket,cred_expire=10
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
JobRequeue=1
MinJobAge=3600
KillWait=30
NodeName=softpair-node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" || { echo "FAIL: slurmctld did not start"; exit 1; }
slurmd -f "$SLURM_CONF" -N softpair-node || { echo "FAIL: slurmd did not start"; exit 1; }
for _ in $(seq 1 60); do sinfo -h -o %T 2> /dev/null | grep -q idle && break; sleep 1; done
check "one-node cluster up (sinfo: idle)" 'sinfo -h -o %T | grep -q idle'

rows=re10_la10,re100_la10
t0=$(date +%s)
"$sp" sweep "$src/reproductions/fig04/sweep.toml" --tier smoke --only "$rows" --out "$work/local" -j 2 --no-post 2> "$work/local.err"
check "local sweep of the two runs" '[ $? -eq 0 ]'
local_s=$(($(date +%s) - t0))

# Two minutes, warned 40 s before. When the warning comes is Slurm's: it
# checks time limits every 30 s and sends the signal once a check finds the
# warning due within the next 30 s (measured on Debian's 22.05 in session 26:
# --time=1 --signal=@58 was warned at the first check after the start, 0-30 s
# in, and a task restarting just before a check got ~1 s per try and never
# finished); sbatch(1) allows "up to 60 seconds earlier than specified". So
# each try here computes at least 20 s (documented; 50 s measured) and is warned
# within 80 s, before a run of the smoke tier (about 2.3 min on one core) ends.
limit_min=2 warn_s=40
least_s=$((limit_min * 60 - warn_s - 60))
make -s -C "$src" fig4 BUILD="$build" SCHEDULER=slurm RES=smoke OUT="$work/slurm" ONLY="$rows" \
  SLURM_TIME=$limit_min SLURM_SIGNAL=$warn_s THREADS=1 > "$work/submit.out" 2> "$work/submit.err"
check "make fig4 SCHEDULER=slurm submits" '[ $? -eq 0 ] && grep -q "submitted 2 runs as Slurm job array" "$work/submit.err"'
job=$(tail -n 1 "$work/submit.out")
check "sbatch returned a job id" '[[ "$job" =~ ^[0-9]+$ ]]'
check "the batch script sets the limit, the warning and requeue" \
  'grep -q "^#SBATCH --time=$limit_min$" "$work"/slurm/slurm/array-*.sh && grep -q "^#SBATCH --signal=B:USR1@$warn_s$" "$work"/slurm/slurm/array-*.sh && grep -q "^#SBATCH --requeue$" "$work"/slurm/slurm/array-*.sh'
for _ in $(seq 1 900); do [ -z "$(squeue -h -j "$job" 2> /dev/null)" ] && break; sleep 1; done
slurm_s=$(($(date +%s) - t0 - local_s))
check "the job array ended within 15 minutes" '[ -z "$(squeue -h -j "$job")" ]'

for r in ${rows//,/ }; do
  check "$r finished on the cluster" '[ "$(attr "$work/slurm/$r" status)" = finished ]'
  check "$r: the series equal the local run's bit for bit" 'h5diff -q "$work/local/$r/series.h5" "$work/slurm/$r/series.h5" /series'
done
logs=$(ls "$work"/slurm/slurm/"${job}"_*.log 2> /dev/null)
check "each task was warned, checkpointed and requeued, then resumed" \
  '[ "$(grep -l "requeued" $logs | wc -l)" = 2 ] && [ "$(grep -l "restart [1-9]" $logs | wc -l)" = 2 ]'
# Seconds each warned try ran: its start to its requeue (the task log's stamps).
tries=$(awk '/: restart [0-9]+,/ { s = $(NF - 2) } /requeued/ { print s, $NF }' $logs | while read -r a b; do echo $(($(date -d "$b" +%s) - $(date -d "$a" +%s))); done | tr '\n' ' ')
echo "warned tries ran: ${tries}s"
short=0
for t in $tries; do [ "$t" -ge $least_s ] || short=1; done
check "every warned try ran at least $least_s s (the limit less the warning less sbatch(1)'s 60 s)" '[ -n "$tries" ] && [ $short = 0 ]'
resumed=1
for r in ${rows//,/ }; do grep -q "interrupted at step" "$work/slurm/$r/log.txt" || resumed=0; done
check "the resumed runs resumed from their checkpoints" '[ $resumed = 1 ]'
check "every task ended with exit status 0" '[ "$(grep -l "exit status 0" $logs | wc -l)" = 2 ]'

make -s -C "$src" fig4 BUILD="$build" RES=smoke OUT="$work/slurm" ONLY="$rows" > /dev/null 2> "$work/after.err"
check "make fig4 afterwards runs nothing" '[ $? -eq 0 ] && ! grep -q "starting\|resuming" "$work/after.err" && grep -q "2 done" "$work/after.err"'
echo "slurm test: local sweep ${local_s} s, through Slurm ${slurm_s} s"
if [ $fail -ne 0 ]; then
  echo "--- submit.err"; cat "$work/submit.err"
  for l in $logs; do echo "--- $l"; cat "$l"; done
  echo "--- slurmctld.log (tail)"; tail -n 30 "$work/log/slurmctld.log"
fi
exit $fail
