#!/usr/bin/env bash
# The ur backend's control loop paced by `testbed virtual ur` on loopback: the UR5 holding its
# pose for SECONDS (default 60) at 125 Hz (CB3) and 500 Hz (e-Series). Prints, per rate, the
# loop period (mean, p99, max), its deviation from the nominal period at p99 and max, missed
# and late cycles, and the compute time per cycle, from the run's metrics.json (the loop's own
# measurement, hal/realtime_clock.h). Timing only: nothing is asserted. The README's figures
# come from here. Usage: ur_loop_bench.sh TESTBED [SECONDS]
set -euo pipefail
testbed="${1:?usage: ur_loop_bench.sh TESTBED [SECONDS]}"
seconds="${2:-60}"
here="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d /tmp/testbed_ur_loop_XXXXXX)"
vpid=""
trap '[[ -n "$vpid" ]] && kill -INT "$vpid" 2> /dev/null; rm -rf "$work"' EXIT
# With TESTBED_BENCH_JSON set, the figures also go to that file as {"name": value} (make bench).
[[ -n "${TESTBED_BENCH_JSON:-}" ]] && echo "{}" > "$TESTBED_BENCH_JSON"
echo "| rate | controller | period mean ms | p99 ms | max ms | p99 deviation ms | max deviation ms | missed | late | stalled (> 3 periods) | compute p99 ms | outcome |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for spec in "125 cb3" "500 e-series"; do
  read -r rate version <<< "$spec"
  "$testbed" virtual ur --version "$version" --rtde-port 0 --dashboard-port 0 --primary-port 0 \
    --secondary-port 0 --out "$work/virtual_$rate" --duration $((seconds + 60)) > "$work/v$rate.txt" 2>&1 &
  vpid=$!
  for _ in $(seq 100); do grep -q "rtde " "$work/v$rate.txt" && break; sleep 0.1; done
  read -r rtde dash secondary <<< "$(sed -nE 's/.*rtde ([0-9]+) dashboard ([0-9]+) primary [0-9]+ secondary ([0-9]+).*/\1 \2 \3/p' "$work/v$rate.txt")"
  "$testbed" run "$here/scenarios/ur5_lines_ik.yaml" --no-render --out "$work/run_$rate" \
    --set task.type=hold --set task.hold_s="$seconds" --set duration_s=$((seconds + 10)) \
    --set control.rate_hz="$rate" --set control.watchdog_s=2 \
    --set devices.arm.backend=ur --set devices.arm.ur.host=127.0.0.1 \
    --set devices.arm.ur.rtde_port="$rtde" --set devices.arm.ur.dashboard_port="$dash" \
    --set devices.arm.ur.script_port="$secondary" > "$work/run_$rate.txt" 2>&1 || true
  kill -INT "$vpid"; wait "$vpid" || true; vpid=""
  python3 - "$work/run_$rate/metrics.json" "$rate" "$version" << 'PY'
import json, os, sys
m = json.load(open(sys.argv[1]))
r = m["run"]
p = r["cycle_period_s"]
nominal = p["nominal"]
print(f"| {sys.argv[2]} Hz | {sys.argv[3]} | {p['mean']*1e3:.4f} | {p['p99']*1e3:.3f} | {p['max']*1e3:.3f} | "
      f"{(p['p99']-nominal)*1e3:.3f} | {(p['max']-nominal)*1e3:.3f} | {r['missed_cycles']} of {r['cycles']} | "
      f"{r['late_cycles']} | {r.get('stalled_cycles', 0)} | {r['cycle_compute_s']['p99']*1e3:.3f} | {m['outcome']['status']} |")
out = os.environ.get("TESTBED_BENCH_JSON")
if out:
    figures = json.load(open(out))
    key = f"{sys.argv[2]}hz_{sys.argv[3]}_"
    figures.update({key + "period_p99_ms": p["p99"] * 1e3,
                    key + "deviation_p99_ms": (p["p99"] - nominal) * 1e3,
                    key + "deviation_max_ms": (p["max"] - nominal) * 1e3,
                    key + "missed_cycles": r["missed_cycles"], key + "cycles": r["cycles"],
                    key + "stalled_cycles": r.get("stalled_cycles", 0),
                    key + "compute_p99_ms": r["cycle_compute_s"]["p99"] * 1e3})
    json.dump(figures, open(out, "w"), indent=2)
PY
done
