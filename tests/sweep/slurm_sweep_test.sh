#!/usr/bin/env bash
# The 12-run sweep of local_sweep_test.cc through a real single-node Slurm: starts munged,
# slurmctld and slurmd (Debian's slurm-wlm 22.05 and munge) on this machine, as root, with
# every state, spool, log and socket file in a temporary folder and ports of its own (so it
# touches no system Slurm or munge); runs the sweep with `testbed sweep submit --slurm`
# (sbatch --array) and locally with --jobs 2, and checks the two collected tables are equal row
# for row (the sim runs are deterministic). The daemons are stopped by their pid files when the
# script ends, however it ends. Exit 77 (ctest: skipped) with the reason where Slurm cannot
# start; every wait is bounded.
# Usage: slurm_sweep_test.sh TESTBED_BINARY SOURCE_DIR
set -uo pipefail
testbed="${1:?usage: slurm_sweep_test.sh TESTBED_BINARY SOURCE_DIR}"
source_dir="${2:?usage: slurm_sweep_test.sh TESTBED_BINARY SOURCE_DIR}"

skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}
fail() {
  echo "FAILED: $*" >&2
  exit 1
}

[[ $(id -u) -eq 0 ]] || skip "starting munged and slurmd needs root (this user is $(id -un))"
for tool in munged munge slurmctld slurmd sbatch squeue sinfo runuser; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (tools/install-deps.sh --test)"
done
id munge > /dev/null 2>&1 || skip "no munge user (the munge package creates it)"

work="$(mktemp -d /tmp/testbed_slurm_sweep_XXXXXX)"
chmod 755 "$work"
pid_files=()
stop_daemons() {
  # Last started first; SIGTERM, then SIGKILL after 10 s.
  for ((i = ${#pid_files[@]} - 1; i >= 0; i--)); do
    local f="${pid_files[i]}"
    [[ -s "$f" ]] || continue
    local pid
    pid="$(cat "$f")"
    kill "$pid" 2> /dev/null || continue
    for _ in $(seq 100); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2> /dev/null || true
  done
}
show_logs() {
  for log in "$work"/munge/munged.log "$work"/slurmctld.log "$work"/slurmd.log; do
    [[ -f "$log" ]] && { echo "--- $log (last lines)"; tail -n 15 "$log"; }
  done >&2
}
trap 'stop_daemons; rm -rf "$work"' EXIT

# munged as the munge user, its socket in our folder (munged wants the folder executable by all).
mkdir -p "$work/munge"
chown munge:munge "$work/munge"
chmod 711 "$work/munge"
if [[ ! -s /etc/munge/munge.key ]]; then
  if command -v mungekey > /dev/null; then
    runuser -u munge -- mungekey --create --keyfile=/etc/munge/munge.key || skip "mungekey failed"
  else
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 2> /dev/null
    chown munge:munge /etc/munge/munge.key
    chmod 400 /etc/munge/munge.key
  fi
fi
socket="$work/munge/munge.sock"
pid_files+=("$work/munge/munged.pid")
runuser -u munge -- munged --socket="$socket" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" ||
  { show_logs; skip "munged did not start"; }
for _ in $(seq 50); do [[ -S "$socket" ]] && break; sleep 0.1; done
munge -S "$socket" -n | unmunge -S "$socket" > /dev/null ||
  { show_logs; skip "munge cannot encode and decode a credential"; }

# slurm.conf: one node with 2 CPUs, the plugins that need no cgroups, ports of our own.
host="$(hostname -s)"
port=$((20000 + RANDOM % 20000))
conf="$work/slurm.conf"
mkdir -p "$work/state" "$work/spool"
cat > "$conf" << CONF
ClusterName=testbedsweep
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=sweeps Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
pid_files+=("$work/slurmctld.pid")
slurmctld -f "$conf" || { show_logs; skip "slurmctld did not start"; }
pid_files+=("$work/slurmd.pid")
slurmd -f "$conf" || { show_logs; skip "slurmd did not start"; }
ready=""
for _ in $(seq 300); do
  state="$(sinfo -h -o %T 2> /dev/null | head -n 1)"
  if [[ "$state" == "idle" ]]; then ready=1; break; fi
  sleep 0.1
done
[[ -n "$ready" ]] || { show_logs; skip "the node did not come up idle within 30 s (state: ${state:-none})"; }

# The sweep, as local_sweep_test.cc writes it.
sweep="$work/twelve.yaml"
cat > "$sweep" << YAML
base: $source_dir/scenarios/irb120_force_step_250hz.yaml
set:
  task.force.control_s: 1.0
grid:
  force_controller.type: [pid, impedance_rls, lqg, mpc]
  seed: {from: 1, to: 3}
figures:
  settling_2_s: force_control.step.settling_time_2_s
  force_max_N: force.tool_force_max_N
  cycles: run.cycles
YAML

t0=$(date +%s.%N)
"$testbed" sweep run "$sweep" --out "$work/local" --jobs 2 > "$work/local.txt" 2>&1 ||
  { cat "$work/local.txt"; fail "the local sweep failed"; }
t1=$(date +%s.%N)
"$testbed" sweep submit "$sweep" --slurm --out "$work/slurm" --max-parallel 2 --time 5:00 \
  > "$work/submit.txt" 2>&1 || { cat "$work/submit.txt"; show_logs; fail "sweep submit failed"; }
cat "$work/submit.txt"
job="$(sed -n 's/^submitted job \([0-9]*\) .*/\1/p' "$work/submit.txt")"
[[ -n "$job" ]] || fail "no job id in the submit output"
grep -q -- '--array=0-11%2' "$work/slurm/slurm/twelve.sbatch" || fail "the array is not 0-11%2"
done_in_queue=""
for _ in $(seq 1200); do  # at most 120 s
  if [[ -z "$(squeue -h -j "$job" 2> /dev/null)" ]]; then done_in_queue=1; break; fi
  sleep 0.1
done
t2=$(date +%s.%N)
[[ -n "$done_in_queue" ]] || { squeue; show_logs; fail "job $job still queued after 120 s"; }

"$testbed" sweep collect "$sweep" --out "$work/local" > /dev/null || fail "collect (local) failed"
"$testbed" sweep collect "$sweep" --out "$work/slurm" > "$work/collect.txt" ||
  fail "collect (slurm) failed"
cat "$work/collect.txt"
grep -q "12 runs, 12 finished, 0 failed, 0 missing" "$work/collect.txt" ||
  { ls "$work/slurm/slurm"; cat "$work"/slurm/slurm/task_*.out | tail -n 20; fail "not every array task finished"; }
[[ "$(wc -l < "$work/slurm/results.csv")" -eq 13 ]] || fail "results.csv is not 12 rows"
if ! diff "$work/local/results.csv" "$work/slurm/results.csv"; then
  fail "the Slurm table differs from the local one"
fi
# Figures for the README (not asserted): wall time of each mode for the same 12 runs.
awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN {
  printf "local --jobs 2: %.1f s; slurm (2 CPUs, submit to empty queue): %.1f s; ", b - a, c - b;
  printf "overhead %.2f s per run per CPU\n", ((c - b) - (b - a)) / 6 }'
echo "PASSED: 12 runs through sbatch --array, table equal to the local one row for row"
