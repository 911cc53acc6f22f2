#!/usr/bin/env bash
# Wall time of `testbed sweep run` against the number of runs at --jobs 1 and --jobs 2: the
# 250 Hz force step (PID, seeds 1..N, 3 s of force control, about 1.3 s per run including its
# report) as the unit of work. Prints one table row per (runs, jobs); the README's figures come
# from here. Timing only: nothing is asserted. Usage: sweep_scaling.sh TESTBED [RUNS...]
set -euo pipefail
testbed="${1:?usage: sweep_scaling.sh TESTBED [RUNS...]}"
shift
counts=(4 8 16 32)
if (($# > 0)); then counts=("$@"); fi
here="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d /tmp/testbed_sweep_scaling_XXXXXX)"
trap 'rm -rf "$work"' EXIT
echo "| runs | --jobs 1 wall s | --jobs 2 wall s | speed-up | per run at --jobs 1 s |"
echo "| --- | --- | --- | --- | --- |"
for n in "${counts[@]}"; do
  cat > "$work/n$n.yaml" << YAML
base: $here/scenarios/irb120_force_step_250hz.yaml
grid:
  seed: {from: 1, to: $n}
figures:
  settling_2_s: force_control.step.settling_time_2_s
YAML
  walls=()
  for jobs in 1 2; do
    rm -rf "$work/out"
    t0=$(date +%s.%N)
    "$testbed" sweep run "$work/n$n.yaml" --out "$work/out" --jobs "$jobs" > /dev/null
    t1=$(date +%s.%N)
    walls+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')")
  done
  awk -v n="$n" -v a="${walls[0]}" -v b="${walls[1]}" \
    'BEGIN { printf "| %d | %.1f | %.1f | %.2fx | %.2f |\n", n, a, b, a / b, a / n }'
done
