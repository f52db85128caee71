#!/usr/bin/env bash
# A single-node Slurm cluster for one test: munge, slurmctld and slurmd from a generated
# slurm.conf in a temporary folder, talking over 127.0.0.1 only. Where it can, the whole test
# runs in its own network and PID namespaces (unshare): the daemons see nothing but loopback,
# and none of them can outlive the test. Then:
#   1. a sweep of 2 values x 2 seeds of a 2 s scenario with --backend slurm gives a sweep.csv
#      byte-identical to the same sweep with --backend local;
#   2. the same sweep again, one array task cancelled on purpose: the sweep reports that task,
#      --resume resubmits exactly it, and the merged result is again the local one.
# usage: slurm_cluster_test.sh DYNOBS      exit 0 pass, 1 fail, 77 skipped (Slurm cannot start)
#        slurm_cluster_test.sh DYNOBS SWEEP-ARGS...   instead of the test, time that sweep on the
#        cluster with --backend slurm (README "Running wide": the local-cluster throughput)
set -euo pipefail
dynobs=$(readlink -f "${1:?usage: slurm_cluster_test.sh DYNOBS [SWEEP-ARGS...]}")
shift

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "a private Slurm cluster needs root (munged, slurmd); run as root to test --backend slurm"
for c in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$c" >/dev/null || skip "$c not found: tools/setup installs munge, slurmctld, slurmd and slurm-client"
done

# Into fresh network and PID namespaces, once: nothing reaches out, and every daemon dies with
# PID 1, which dies with unshare (--kill-child): even a test killed on timeout leaves no daemon.
# Slurm resolves its listening address with AI_ADDRCONFIG, which ignores loopback: a veth pair
# inside the namespace (connected to nothing) gives it one non-loopback address.
netns_up() {
  ip link set lo up &&
    ip link add dynobs0 type veth peer name dynobs1 &&
    ip addr add 10.254.0.1/30 dev dynobs0 &&
    ip link set dynobs0 up && ip link set dynobs1 up
}
if [ -z "${DYNOBS_SLURM_TEST_NS:-}" ]; then
  if unshare --net --pid --fork --mount-proc bash -c "$(declare -f netns_up); netns_up" 2>/dev/null; then
    export DYNOBS_SLURM_TEST_NS=1
    exec unshare --net --pid --fork --mount-proc --kill-child bash "$0" "$dynobs" "$@"
  fi
  echo "note: no network/PID namespace here; the cluster runs beside the host's processes"
  export DYNOBS_SLURM_TEST_NS=host
fi
if [ "$DYNOBS_SLURM_TEST_NS" = 1 ]; then
  netns_up
  ports=(6817 6818)
else
  read -r -a ports < <(python3 -c 'import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])')
fi

t=$(mktemp -d /tmp/dynobs-slurm-test.XXXXXX)
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for f in "$t"/log/*.log "$t"/sweep_cancel/logs/*.out; do
      [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$t"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM
mkdir -p "$t"/{munge,state,spool,run,log}
chmod 755 "$t"/munge

# munge, on its own key and socket (the host's munged, if any, is left alone).
dd if=/dev/urandom of="$t/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$t/munge/munge.key"
munged --force --key-file="$t/munge/munge.key" --socket="$t/munge/munge.socket" \
  --pid-file="$t/munge/munged.pid" --log-file="$t/log/munged.log" --seed-file="$t/munge/seed" \
  || skip "munged does not start here: $(tail -n 3 "$t/log/munged.log" 2>/dev/null)"
pids+=("$(cat "$t/munge/munged.pid")")

host=$(hostname -s)
cat >"$t/slurm.conf" <<CONF
ClusterName=dynobstest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$t/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/run/slurmctld.pid
SlurmdPidFile=$t/run/slurmd.pid
SlurmctldLogFile=$t/log/slurmctld.log
SlurmdLogFile=$t/log/slurmd.log
PlugStackConfig=$t/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
KillWait=2
NodeName=dynobs1 NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=dynobs1 Default=YES MaxTime=INFINITE State=UP
CONF
: >"$t/plugstack.conf"
export SLURM_CONF="$t/slurm.conf"

slurmctld -f "$SLURM_CONF" -i || skip "slurmctld does not start here: $(tail -n 3 "$t/log/slurmctld.log" 2>/dev/null)"
for _ in $(seq 100); do [ -s "$t/run/slurmctld.pid" ] && break; sleep 0.1; done
[ -s "$t/run/slurmctld.pid" ] || skip "slurmctld does not start here: $(tail -n 3 "$t/log/slurmctld.log" 2>/dev/null)"
pids+=("$(cat "$t/run/slurmctld.pid")")
slurmd -f "$SLURM_CONF" -N dynobs1 || skip "slurmd does not start here: $(tail -n 3 "$t/log/slurmd.log" 2>/dev/null)"
for _ in $(seq 100); do [ -s "$t/run/slurmd.pid" ] && break; sleep 0.1; done
[ -s "$t/run/slurmd.pid" ] && pids+=("$(cat "$t/run/slurmd.pid")")
state=""
for _ in $(seq 300); do
  state=$(sinfo --noheader --format=%T 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 0.1
done
[ "$state" = idle ] || skip "the Slurm node does not come up here (state '$state'): $(tail -n 3 "$t/log/slurmd.log" 2>/dev/null)"
echo "cluster up: slurmctld on 127.0.0.1:${ports[0]}, node dynobs1 idle with $(nproc) CPUs"

if [ $# -gt 0 ]; then
  start=$(date +%s.%N)
  "$dynobs" "$@" --backend slurm --poll 0.5 --quiet --out "$t/measure" || fail "the sweep failed"
  end=$(date +%s.%N)
  jobs=$(ls "$t/measure/jobs" | grep -c '\.json$')
  python3 -c "import sys; j, s = int(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2]); print(f'throughput: {j} jobs in {s:.1f} s on $(nproc) CPUs = {j / s * 3600:.0f} jobs per hour')" \
    "$jobs" "$start" "$end"
  exit 0
fi

spec=(sweep table2_pedestrians --duration 2 --seeds 1..2 --set perception.dbscan.eps=0.3,0.5 --quiet)

# 1. The same sweep on local cores and as a job array: the same bytes.
"$dynobs" "${spec[@]}" --jobs 2 --out "$t/sweep_local" || fail "the local sweep failed"
"$dynobs" "${spec[@]}" --backend slurm --jobs-per-task 2 --poll 0.2 --out "$t/sweep_slurm" \
  || fail "the Slurm sweep failed"
cmp "$t/sweep_local/sweep.csv" "$t/sweep_slurm/sweep.csv" || fail "sweep.csv differs between --backend slurm and local"
cmp "$t/sweep_local/summary.csv" "$t/sweep_slurm/summary.csv" || fail "summary.csv differs"
[ -s "$t/sweep_slurm/logs/task-1.out" ] || fail "no log of array task 1"
echo "ok: --backend slurm (2 tasks of 2 jobs) merges to the bytes of --backend local"

# 2. One task cancelled on purpose. The array is submitted held (sbatch --hold through
# --slurm-args), so that task 1 is certainly cancelled before it runs; the rest is released.
out="$t/cancel.out"
"$dynobs" "${spec[@]}" --backend slurm --jobs-per-task 1 --poll 0.2 --slurm-args "--hold" \
  --out "$t/sweep_cancel" >"$out" 2>&1 &
sweep=$!
job=""
for _ in $(seq 300); do
  job=$(squeue --noheader --name=dynobs-sweep_cancel --format=%F 2>/dev/null | head -n 1)
  [ -n "$job" ] && break
  sleep 0.1
done
[ -n "$job" ] || { kill "$sweep" 2>/dev/null; fail "the held array did not appear in squeue"; }
scancel "${job}_1"
scontrol release "$job"
rc=0
wait "$sweep" || rc=$?
cat "$out"
[ $rc -eq 1 ] || fail "a sweep with a cancelled task exited $rc, expected 1"
# Without accounting Slurm forgets a task cancelled before it ran: the sweep knows it from its
# missing result, and names it with its job.
grep -q "task 1 (.*): seed-1__method-paper__perception.dbscan.eps-0.5; log" "$out" \
  || fail "the cancelled task 1 is not reported with its job"
grep -c "^  task " "$out" | grep -qx 1 || fail "tasks other than 1 are reported as failed"
grep -q "dynobs sweep --resume $t/sweep_cancel" "$out" || fail "no --resume hint"
[ ! -e "$t/sweep_cancel/sweep.csv" ] || fail "an incomplete sweep wrote sweep.csv"
n=$(ls "$t/sweep_cancel/jobs" | grep -c '\.json$' || true)
[ "$n" -eq 3 ] || fail "expected 3 results beside the cancelled task, found $n"

out="$t/resume.out"
"$dynobs" sweep --resume "$t/sweep_cancel" --slurm-args "" --poll 0.2 >"$out" 2>&1 \
  || { cat "$out"; fail "the resumed sweep failed"; }
cat "$out"
grep -q "4 jobs, 3 already complete" "$out" || fail "the resume did not find 3 complete jobs"
grep -q "(1 array tasks, 1 jobs)" "$out" || fail "the resume did not resubmit exactly the cancelled task"
cmp "$t/sweep_local/sweep.csv" "$t/sweep_cancel/sweep.csv" || fail "the resumed sweep.csv differs from local"
echo "ok: the cancelled task is reported, --resume resubmits exactly it, sweep.csv is the local one"
