#!/usr/bin/env bash
# The abb backend's control loop paced by `testbed virtual abb` on loopback: the IRB120 holding
# its pose for SECONDS (default 20; pass 60 for the issue's full minute) with EGM at 250 Hz
# (4 ms, the fastest \SampleRate). Prints the loop period (mean, p99, max), its deviation from
# the nominal 4 ms at p99 and max, missed and late cycles, and the compute time per cycle, from
# the run's metrics.json (the loop's own measurement, hal/realtime_clock.h), plus the EGM
# datagrams the virtual controller sent and got back. Timing only: nothing is asserted. The
# README's figures come from here. Usage: abb_loop_bench.sh TESTBED [SECONDS]
set -euo pipefail
testbed="${1:?usage: abb_loop_bench.sh TESTBED [SECONDS]}"
seconds="${2:-20}"
work="$(mktemp -d /tmp/testbed_abb_loop_XXXXXX)"
vpid=""
trap '[[ -n "$vpid" ]] && kill -INT "$vpid" 2> /dev/null; rm -rf "$work"' EXIT
# A UDP port for the PC's end of EGM, free a moment ago.
pc_port="$(python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
printf 'name: abb_loop_bench\ncell: irb120_fingerprint\n' > "$work/hold.yaml"
"$testbed" virtual abb --rws-port 0 --egm-port "$pc_port" --out "$work/virtual" \
  --duration $((seconds + 60)) > "$work/virtual.txt" 2>&1 &
vpid=$!
for _ in $(seq 100); do grep -q "rws " "$work/virtual.txt" && break; sleep 0.1; done
rws="$(sed -nE 's/.*rws ([0-9]+) egm-pc.*/\1/p' "$work/virtual.txt")"
"$testbed" run "$work/hold.yaml" --no-render --out "$work/run" \
  --set task.type=hold --set task.hold_s="$seconds" --set duration_s=$((seconds + 10)) \
  --set control.rate_hz=250 --set control.watchdog_periods=50 \
  --set devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 \
  --set devices.arm.abb.rws_port="$rws" --set devices.arm.abb.egm_port="$pc_port" \
  --set devices.tool_force.backend=abb --set devices.wrist.backend=abb \
  --set devices.plate.backend=mock > "$work/run.txt" 2>&1 || true
kill -INT "$vpid"; wait "$vpid" || true; vpid=""
echo "| rate | period mean ms | p99 ms | max ms | p99 deviation ms | max deviation ms | missed | late | compute p99 ms | EGM (virtual) |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
python3 - "$work/run/metrics.json" "$work/virtual.txt" << 'PY'
import json, os, re, sys
m = json.load(open(sys.argv[1]))
r = m["run"]
p = r["cycle_period_s"]
nominal = p["nominal"]
v = open(sys.argv[2]).read()
s = re.search(r"EgmRobot sent (\d+) EgmSensor received (\d+)", v)
egm = f"{s.group(1)} EgmRobot sent, {s.group(2)} EgmSensor back" if s else "?"
print(f"| 250 Hz | {p['mean']*1e3:.4f} | {p['p99']*1e3:.3f} | {p['max']*1e3:.3f} | "
      f"{(p['p99']-nominal)*1e3:.3f} | {(p['max']-nominal)*1e3:.3f} | {r['missed_cycles']} of {r['cycles']} | "
      f"{r['late_cycles']} | {r['cycle_compute_s']['p99']*1e3:.3f} | {egm} |")
out = os.environ.get("TESTBED_BENCH_JSON")
if out:  # make bench: the figures as {"name": value} for build/bench/summary.json
    json.dump({"250hz_period_p99_ms": p["p99"] * 1e3,
               "250hz_deviation_p99_ms": (p["p99"] - nominal) * 1e3,
               "250hz_deviation_max_ms": (p["max"] - nominal) * 1e3,
               "250hz_missed_cycles": r["missed_cycles"], "250hz_cycles": r["cycles"],
               "250hz_compute_p99_ms": r["cycle_compute_s"]["p99"] * 1e3},
              open(out, "w"), indent=2)
PY
