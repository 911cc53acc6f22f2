#!/usr/bin/env python3
"""The console's update latency, loop -> page: `testbed console` runs a UR5 hold on the mock_rt
arm (real-time paced, RATE Hz, SECONDS long); this script is the page (an SSE client on
loopback) and, beside it, watches log.csv with a 1 ms poll.

For each force sample the page receives it knows the row's loop time t_s. The loop's clock
starts at its first state; its offset to this machine's monotonic clock is estimated as the
smallest (time the row appeared in log.csv - t_s) over the run (a row written just before a
flush of the log's writer: within a control period). Then, per sample:
  loop -> page = received - (offset + t_s)   (the whole chain: the log's writer batching, the
                                              console's poll, SSE on loopback)
  file -> page = received - appeared in log.csv   (the console's share)
Timing only: nothing is asserted. The README's figures come from here.
Usage: console_latency_bench.py TESTBED [SECONDS] [RATE_HZ]"""
import http.client
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time


def percentile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(round(p / 100.0 * (len(v) - 1))))]


def main():
    testbed = sys.argv[1]
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
    rate = float(sys.argv[3]) if len(sys.argv) > 3 else 500.0
    work = tempfile.mkdtemp(prefix='console_latency_')
    os.makedirs(f'{work}/scenarios')
    with open(f'{work}/scenarios/latency_hold.yaml', 'w') as f:
        f.write(f"""name: latency_hold
cell: ur5_draw
duration_s: {seconds + 30}
control: {{rate_hz: {rate}}}
task: {{type: hold, hold_s: {seconds}}}
devices:
  arm: {{backend: mock_rt}}
  tool_force: {{backend: mock, mock: {{force_N: [0, 0, 1.5]}}}}
outputs: {{render: {{enabled: false}}}}
""")
    console = subprocess.Popen([testbed, 'console', '--port', '0', '--scenarios',
                                f'{work}/scenarios', '--runs', f'{work}/runs'],
                               stdout=subprocess.PIPE, text=True)
    try:
        line = console.stdout.readline()
        m = re.search(r'http://([\d.]+):(\d+)/\?token=([0-9a-f]+)', line)
        host, port, token = m.group(1), int(m.group(2)), m.group(3)
        received = {}  # t_s -> monotonic time the page got it
        appeared = {}  # t_s -> monotonic time the row was seen in log.csv
        done = threading.Event()

        def listen():
            c = http.client.HTTPConnection(host, port, timeout=10)
            c.request('GET', '/api/events')
            r = c.getresponse()
            event = None
            while not done.is_set():
                raw = r.fp.readline()
                if not raw:
                    break
                now = time.monotonic()
                s = raw.decode().rstrip('\n')
                if s.startswith('event: '):
                    event = s[7:]
                elif s.startswith('data: ') and event == 'samples':
                    for t in json.loads(s[6:])['t']:
                        received.setdefault(t, now)
                elif s.startswith('data: ') and event == 'state':
                    if json.loads(s[6:])['state'] == 'ended':
                        done.set()

        listener = threading.Thread(target=listen, daemon=True)
        listener.start()
        time.sleep(0.5)
        c = http.client.HTTPConnection(host, port, timeout=10)
        c.request('POST', '/api/run', json.dumps({'scenario': 'latency_hold'}),
                  {'X-Testbed-Token': token, 'Content-Type': 'application/json'})
        run = json.loads(c.getresponse().read())['run']
        log = f'{work}/runs/{run}/log.csv'
        offset, partial, header = 0, b'', None
        deadline = time.monotonic() + seconds + 60
        while not done.is_set() and time.monotonic() < deadline:
            try:
                with open(log, 'rb') as f:
                    f.seek(offset)
                    chunk = f.read()
            except FileNotFoundError:
                chunk = b''
            now = time.monotonic()
            offset += len(chunk)
            partial += chunk
            *lines, partial = partial.split(b'\n')
            for ln in lines:
                if header is None:
                    header = ln.decode().split(',')
                    continue
                appeared.setdefault(float(ln.split(b',')[header.index('t_s')]), now)
            time.sleep(0.001)
        both = [t for t in received if t in appeared]
        clock_offset = min(appeared[t] - t for t in appeared)
        total_ms = [1e3 * (received[t] - (clock_offset + t)) for t in both]
        share_ms = [1e3 * (received[t] - appeared[t]) for t in both]
        print(f'{len(both)} samples at {rate:g} Hz over {seconds:g} s '
              f'({len(appeared)} log rows)')
        print('| path | p50 ms | p99 ms | max ms |')
        print('| --- | --- | --- | --- |')
        for name, v in (('loop -> page (log writer + console + SSE)', total_ms),
                        ('log.csv -> page (console poll + SSE)', share_ms)):
            print(f'| {name} | {statistics.median(v):.1f} | {percentile(v, 99):.1f} | '
                  f'{max(v):.1f} |')
    finally:
        console.send_signal(2)
        try:
            console.wait(timeout=30)
        except subprocess.TimeoutExpired:
            console.kill()
        subprocess.run(['rm', '-rf', work])


if __name__ == '__main__':
    main()
