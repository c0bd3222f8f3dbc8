#!/usr/bin/env bash
# Campaigns on a real single-node Slurm (ctest label slurm): munged, slurmctld
# and slurmd started as root in a temporary folder on private ports; six
# short CFD bounces (cfd-bounces.toml) and a four-shard reduced sweep
# (reduced-sharded.toml) submitted as job arrays by `bouncekit campaign
# slurm`; one CFD element cancelled after its first checkpoint, the array
# resubmitted: that task resumes, the others are skipped; `campaign collect`
# equals a local `campaign run` of the same files bit for bit. The daemons are
# stopped by their pid files at the end, however the script ends.
#
# Usage: campaign_on_slurm.sh BOUNCEKIT_EXE CAMPAIGN_DIR (this folder)
# Exit 0: passed; 1: failed; 77: skipped (Slurm cannot start here), with the reason.
set -uo pipefail
EXE=$1
SRC=$2
say() { echo "[$(date +%T)] $*"; }
skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAILED: $*"
  [[ -n ${T:-} ]] && ls -R "$T/slurm/out" 2>/dev/null | head -n 60
  exit 1
}

[[ $(id -u) -eq 0 ]] || skip "the daemons run as root here (SlurmUser=root); this is uid $(id -u)"
for p in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$p" >/dev/null || skip "$p is not installed (./setup.sh installs slurm-wlm and munge)"
done

T=$(mktemp -d /tmp/bouncekit-slurm-XXXXXX)
chmod 755 "$T"  # munged wants its socket's folder open to all
cleanup() {
  for d in slurmd slurmctld munged; do
    [[ -f $T/$d.pid ]] && kill "$(cat "$T/$d.pid")" 2>/dev/null
  done
  for _ in $(seq 50); do
    alive=0
    for d in slurmd slurmctld munged; do
      [[ -f $T/$d.pid ]] && kill -0 "$(cat "$T/$d.pid")" 2>/dev/null && alive=1
    done
    ((alive)) || break
    sleep 0.2
  done
  rm -rf "$T"
}
trap cleanup EXIT

# munge with its own key, socket, pid, log and seed files.
head -c 1024 /dev/urandom >"$T/munge.key"
chmod 0400 "$T/munge.key"
munged --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munge.seed" || skip "munged did not start: $(tail -n 2 "$T/munged.log")"

HOST=$(hostname -s)
PORT=$((20000 + ($$ % 10000) * 2))
mkdir -p "$T/state" "$T/spool"
cat >"$T/slurm.conf" <<EOF
ClusterName=bouncekit
SlurmctldHost=$HOST
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
NodeName=$HOST CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld || skip "slurmctld did not start: $(tail -n 3 "$T/slurmctld.log" 2>/dev/null)"
slurmd || skip "slurmd did not start: $(tail -n 3 "$T/slurmd.log" 2>/dev/null)"
for _ in $(seq 100); do
  [[ $(sinfo -h -o %t 2>/dev/null) == idle ]] && break
  sleep 0.2
done
[[ $(sinfo -h -o %t 2>/dev/null) == idle ]] || skip "the node did not come up: $(sinfo 2>&1 | tail -n 1); $(tail -n 2 "$T/slurmd.log")"
say "Slurm up: $(sinfo -h -o '%P %a %D %t %N')"

# The same campaign files twice: one copy for Slurm, one run here.
mkdir -p "$T/slurm" "$T/local"
cp "$SRC"/bounce-coarse.toml "$SRC"/cfd-bounces.toml "$SRC"/reduced-sharded.toml "$T/slurm/"
cp "$SRC"/bounce-coarse.toml "$SRC"/cfd-bounces.toml "$SRC"/reduced-sharded.toml "$T/local/"
S=$T/slurm
CFD=$S/out/cfd-bounces

submit() {  # the job id of `sbatch SCRIPT [ARGS]`
  sbatch --parsable "$@" | cut -d';' -f1
}
wait_jobs() {  # until none of these jobs is in the queue (at most 180 s)
  for _ in $(seq 900); do
    [[ -z $(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null) ]] && return 0
    sleep 0.2
  done
  fail "jobs $* still queued after 180 s: $(squeue)"
}

"$EXE" campaign slurm "$S/cfd-bounces.toml" --max-running 2 || fail "campaign slurm (cfd)"
"$EXE" campaign slurm "$S/reduced-sharded.toml" || fail "campaign slurm (reduced)"
J1=$(submit "$CFD/slurm/cfd-bounces.sbatch")
J2=$(submit "$S/out/reduced-sharded/slurm/reduced-sharded.sbatch")
say "submitted the CFD array as job $J1 and the reduced one as job $J2"

# Cancel task 3 once it has written a checkpoint and before it finishes.
K=$CFD/tasks/task-000003
for _ in $(seq 1500); do
  [[ -f $K/run/checkpoint.bkc ]] && break
  sleep 0.05
done
[[ -f $K/run/checkpoint.bkc && ! -f $K/summary.json ]] || fail "task 3 was not caught between its first checkpoint and its end"
scancel "${J1}_3"
say "cancelled ${J1}_3 at step $(grep -c . "$K/run/timeseries.csv" 2>/dev/null || echo '?') of its time series (checkpoint written)"
wait_jobs "$J1" "$J2"
say "first pass done: $(squeue -h | wc -l) job(s) left"
"$EXE" campaign collect "$S/cfd-bounces.toml" | tee "$T/collect1.txt" || fail "collect after the first pass"
grep -q "5 of 6 task(s) finished" "$T/collect1.txt" || fail "expected 5 of 6 tasks finished after the cancel"
grep -q "missing task 3:" "$T/collect1.txt" || fail "collect does not list task 3 as missing"
before=$(cd "$CFD/tasks" && md5sum task-00000{0,1,2,4,5}/summary.json)

J3=$(submit "$CFD/slurm/cfd-bounces.sbatch")
say "resubmitted the whole CFD array as job $J3"
wait_jobs "$J3"
after=$(cd "$CFD/tasks" && md5sum task-00000{0,1,2,4,5}/summary.json)
[[ $before == "$after" ]] || fail "a finished task was redone by the resubmission"
grep -q "resuming from its checkpoint" "$CFD/slurm/task-3-job$J3.out" || fail "task 3 did not resume: $(cat "$CFD/slurm/task-3-job$J3.out")"
for k in 0 1 2 4 5; do
  grep -q "skipped" "$CFD/slurm/task-$k-job$J3.out" || fail "task $k was not skipped on resubmission"
done
say "resubmission: task 3 resumed ($(grep -h 'task 3' "$CFD/slurm/task-3-job$J3.out" | tail -n 1)); tasks 0-2, 4, 5 skipped"
"$EXE" campaign collect "$S/cfd-bounces.toml" || fail "collect (cfd)"
"$EXE" campaign collect "$S/reduced-sharded.toml" || fail "collect (reduced)"

# The same files on this machine.
"$EXE" campaign run "$T/local/cfd-bounces.toml" --jobs 2 --quiet || fail "local campaign run (cfd)"
"$EXE" campaign run "$T/local/reduced-sharded.toml" --jobs 2 --quiet || fail "local campaign run (reduced)"
"$EXE" campaign collect "$T/local/cfd-bounces.toml" >/dev/null || fail "local collect (cfd)"
"$EXE" campaign collect "$T/local/reduced-sharded.toml" >/dev/null || fail "local collect (reduced)"
for name in cfd-bounces reduced-sharded; do
  # The first line names the campaign file (another folder); every other byte must agree.
  if ! diff <(tail -n +2 "$S/out/$name/$name.csv") <(tail -n +2 "$T/local/out/$name/$name.csv") >"$T/diff.txt"; then
    fail "$name: Slurm and local results differ: $(head -n 5 "$T/diff.txt")"
  fi
  say "$name: $(($(wc -l <"$S/out/$name/$name.csv") - 2)) row(s), Slurm and local equal bit for bit"
done
say "PASSED"
