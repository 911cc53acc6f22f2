#!/usr/bin/env python3
"""`testbed virtual ur` over many clients (issue 27): memory and service over its lifetime.

One `testbed virtual ur` on loopback serves, in order:
  - RUNS `testbed run` of ur5_lines_ik (backend ur, the default watchdogs), one after another:
    a 1 s hold each, or with TASK=lines the whole drawing of the two lines (about 25 s each);
  - CONNECTIONS short client connections, round robin over RTDE (protocol version request and
    its reply), the dashboard (welcome line, `robotmode` and its reply), primary and secondary
    (the version message's first bytes), each closed before the next;
  - one more `testbed run`.
Prints the controller's RSS, VSZ and thread count (/proc/PID/status) before and after the
connections, the connections it did not serve, the connection rate, and each run's exit code.
Figures only: nothing is asserted (the unit tests assert the behaviour). With
TESTBED_BENCH_JSON set, the figures also go there as {"name": value} (make bench).
Usage: virtual_ur_connections_bench.py TESTBED [CONNECTIONS=10000] [RUNS=10]
"""
import json
import os
import pathlib
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent.parent
TIMEOUT_S = 5.0
TASK = os.environ.get("TASK", "hold")


def memory(pid):
    status = pathlib.Path(f"/proc/{pid}/status").read_text()
    field = lambda name: int(re.search(rf"^{name}:\s+(\d+)", status, re.M).group(1))
    return {"rss_mb": field("VmRSS") / 1024.0, "vsz_mb": field("VmSize") / 1024.0,
            "threads": field("Threads")}


def read_exact(s, n):
    data = b""
    while len(data) < n:
        chunk = s.recv(n - len(data))
        if not chunk:
            raise ConnectionError("closed")
        data += chunk
    return data


def read_line(s):
    data = b""
    while not data.endswith(b"\n"):
        chunk = s.recv(1)
        if not chunk:
            raise ConnectionError("closed")
        data += chunk
        if len(data) > 4096:
            raise ConnectionError("no newline")
    return data


def one_connection(ports, k):
    """True when the controller served this connection."""
    kind = ("rtde", "dashboard", "primary", "secondary")[k % 4]
    try:
        with socket.create_connection(("127.0.0.1", ports[kind]), timeout=TIMEOUT_S) as s:
            if kind == "rtde":
                s.sendall(bytes([0, 5, ord("V"), 0, 2]))
                return read_exact(s, 4) == bytes([0, 4, ord("V"), 1])
            if kind == "dashboard":
                if not read_line(s).startswith(b"Connected: Universal Robots Dashboard Server"):
                    return False
                s.sendall(b"robotmode\n")
                return read_line(s).startswith(b"Robotmode: ")
            return len(read_exact(s, 4)) == 4
    except OSError:
        return False


def ur_run(testbed, ports, out):
    sets = ["--set", "devices.arm.backend=ur", "--set", "devices.arm.ur.host=127.0.0.1",
            "--set", f"devices.arm.ur.rtde_port={ports['rtde']}",
            "--set", f"devices.arm.ur.dashboard_port={ports['dashboard']}",
            "--set", f"devices.arm.ur.script_port={ports['secondary']}",
            # The default watchdogs (control.watchdog_s, robot_watchdog_s): what a user runs.
            *(["--set", "task.type=hold", "--set", "task.hold_s=1", "--set", "duration_s=10"]
              if TASK == "hold" else [])]
    r = subprocess.run([testbed, "run", str(HERE / "scenarios" / "ur5_lines_ik.yaml"), "--no-render",
                        "--out", str(out), *sets], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=300)
    if r.returncode != 0:
        print(f"run {out.name}: exit {r.returncode}\n{r.stdout[-2000:]}", file=sys.stderr)
    return r.returncode


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    testbed = argv[1]
    connections = int(argv[2]) if len(argv) > 2 else 10000
    runs = int(argv[3]) if len(argv) > 3 else 10
    work = pathlib.Path(tempfile.mkdtemp(prefix="testbed_vur_conn_"))
    log = open(work / "virtual.txt", "w")
    robot = subprocess.Popen([testbed, "virtual", "ur", "--rtde-port", "0", "--dashboard-port", "0",
                              "--primary-port", "0", "--secondary-port", "0", "--duration",
                              "3600", "--out", str(work / "virtual")],
                             stdout=log, stderr=subprocess.STDOUT)
    try:
        ports = None
        for _ in range(200):
            m = re.search(r"rtde (\d+) dashboard (\d+) primary (\d+) secondary (\d+)",
                          (work / "virtual.txt").read_text())
            if m:
                ports = dict(zip(("rtde", "dashboard", "primary", "secondary"),
                                 map(int, m.groups())))
                break
            time.sleep(0.05)
        if ports is None:
            print("virtual ur did not start:\n" + (work / "virtual.txt").read_text(),
                  file=sys.stderr)
            return 1
        exits = [ur_run(testbed, ports, work / f"run_{i}") for i in range(runs)]
        time.sleep(0.5)
        before = memory(robot.pid)
        t0 = time.monotonic()
        unserved = sum(0 if one_connection(ports, k) else 1 for k in range(connections))
        wall = time.monotonic() - t0
        time.sleep(1.0)  # the last handlers end and are reaped
        after = memory(robot.pid)
        last_exit = ur_run(testbed, ports, work / "run_last")
    finally:
        robot.send_signal(signal.SIGINT)
        try:
            robot.wait(timeout=30)
        except subprocess.TimeoutExpired:
            robot.kill()
            robot.wait()
        log.close()

    print(f"virtual ur over {connections} connections ({connections // 4} per port), "
          f"{runs} ur runs before and 1 after")
    print("| | RSS MB | VSZ MB | threads |")
    print("| --- | --- | --- | --- |")
    for name, m in (("before", before), ("after", after)):
        print(f"| {name} | {m['rss_mb']:.1f} | {m['vsz_mb']:.1f} | {m['threads']} |")
    print(f"growth: RSS {after['rss_mb'] - before['rss_mb']:+.1f} MB, "
          f"VSZ {after['vsz_mb'] - before['vsz_mb']:+.1f} MB")
    print(f"unserved connections: {unserved} of {connections}; "
          f"{connections / wall:.0f} connections/s")
    print(f"ur run exit codes: before {exits}, after [{last_exit}]")
    out = os.environ.get("TESTBED_BENCH_JSON")
    if out:
        json.dump({"rss_before_mb": before["rss_mb"], "rss_after_mb": after["rss_mb"],
                   "vsz_before_mb": before["vsz_mb"], "vsz_after_mb": after["vsz_mb"],
                   "threads_before": before["threads"], "threads_after": after["threads"],
                   "connections": connections, "unserved_connections": unserved,
                   "connections_per_s": connections / wall,
                   "runs_failed": sum(1 for e in exits + [last_exit] if e != 0)},
                  open(out, "w"), indent=2)
    subprocess.run(["rm", "-rf", str(work)], check=False)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
