#!/usr/bin/python3
"""Runs every fenced command block of README.md and docs/*.md that is marked runnable.

A block is runnable when its fence's info string has the word `runnable`:

    ```sh runnable
    build/testbed validate scenarios/demo.yaml
    ```

An HTML comment on the line right before the fence tunes or excuses a block:

    <!-- docs-test: run-args: --set task.type=hold --set task.hold_s=1 -->   (added to each `run`)
    <!-- docs-test: skip: needs a real UR at 192.168.1.10 -->              (why it is not run)

A block with a command in it (a line starting with testbed, build/testbed, ./build/testbed, make,
cmake, ctest or bash) that is neither runnable nor skipped with a reason is a failure: a new
command in the docs is either run here or says why not.

Each runnable block runs as one bash script in a scratch folder holding a copy of scenarios/,
in its own process group (killed at the end with whatever it left running). `testbed`,
`build/testbed` and `./build/testbed` are this script in --wrap mode, which runs the binary:
- `run` gets `--no-render` and the block's run-args;
- `virtual ur|abb|sensor` and `console` are started in the background (a trailing `&` is
  optional), on free ports (port 0, or a free UDP port for the PC's EGM port), and the wrap
  waits for the first line they print (bounded); a later `run` of the block is pointed at them
  (the `ur`/`abb` port keys, the sensor's pty in place of /dev/pts/N);
- every command has a timeout (60 s).
A failing command stops its block; the failure names the file, the line and the command.
Usage: docs_commands_test.py TESTBED_BINARY SOURCE_DIR [FILE.md ...]
"""
import concurrent.futures
import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

COMMAND_TIMEOUT_S = 60
BLOCK_TIMEOUT_S = 180
SERVER_START_TIMEOUT_S = 30
COMMAND_WORDS = ("testbed", "build/testbed", "./build/testbed", "make", "cmake", "ctest", "bash")
DIRECTIVE = re.compile(r"^<!--\s*docs-test:\s*(skip|run-args):\s*(.*?)\s*-->\s*$")
BINARY_AT_START = re.compile(r"(^|(?<=[\s;&|(]))(\./)?build/testbed\b")


class Block:
    def __init__(self, path, line, info, lines, directive):
        self.path, self.line, self.info, self.lines, self.directive = path, line, info, lines, directive

    @property
    def runnable(self):
        return "runnable" in self.info.split()

    def commands(self):
        """(first line, last line, text) of each command: continuations joined, heredocs skipped."""
        out, i = [], 0
        while i < len(self.lines):
            text = self.lines[i].strip()
            start = i
            while text.endswith("\\") and i + 1 < len(self.lines):
                i += 1
                text = text[:-1].rstrip() + " " + self.lines[i].strip()
            heredoc = re.search(r"<<-?\s*'?\"?(\w+)'?\"?", text)
            if heredoc:
                while i + 1 < len(self.lines) and self.lines[i + 1].strip() != heredoc.group(1):
                    i += 1
                i += 1
            if text and not text.startswith("#"):
                out.append((self.line + 1 + start, self.line + 1 + i, text))
            i += 1
        return out

    def count(self):
        """Commands in the block: every one of a runnable block, else the lines a user would type."""
        return len([c for c in self.commands() if self.runnable or c[2].split()[0] in COMMAND_WORDS])

    def has_commands(self):
        if self.info.split()[:1] not in ([], ["sh"], ["bash"], ["shell"], ["console"]):
            return False
        return any(c[2].split()[0] in COMMAND_WORDS for c in self.commands())


def blocks_of(path, rel):
    lines = open(path, encoding="utf-8").read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        m = re.match(r"^(```+|~~~+)\s*(.*)$", lines[i])
        if not m:
            i += 1
            continue
        fence, info, start = m.group(1), m.group(2), i
        j = i + 1
        while j < len(lines) and not lines[j].startswith(fence):
            j += 1
        d = DIRECTIVE.match(lines[start - 1]) if start > 0 else None
        blocks.append(Block(rel, start + 1, info, lines[start + 1:j], (d.group(1), d.group(2)) if d else None))
        i = j + 1
    return blocks


def script_of(block, prelude):
    body = []
    for line in block.lines:
        line = BINARY_AT_START.sub("testbed", line)
        # Servers background themselves (the wrap waits for their first line), so a trailing
        # `&` would only hide a failed start.
        if re.match(r"^\s*testbed\s+(virtual|console)\b", line):
            line = re.sub(r"\s&\s*(#.*)?$", r" \1", line)
        body.append(line)
    head = (f"source {shlex.quote(prelude)}; set -o pipefail; "
            "trap 'echo \"docs-test-failed-line $LINENO exit $?\" >&2; exit 1' ERR")
    return head + "\n" + "\n".join(body) + "\n"


PRELUDE = """testbed() { /usr/bin/python3 "$DOCS_TEST_SELF" --wrap "$@"; }
make() { echo "docs test: make is not run inside a runnable block" >&2; return 1; }
"""


def run_block(block, binary, source, scratch_root, index):
    scratch = os.path.join(scratch_root, f"block{index:02d}")
    os.makedirs(os.path.join(scratch, ".docs_test_state"))
    shutil.copytree(os.path.join(source, "scenarios"), os.path.join(scratch, "scenarios"))
    prelude = os.path.join(scratch, ".docs_test_prelude.sh")
    with open(prelude, "w") as f:
        f.write(PRELUDE)
    script = os.path.join(scratch, ".docs_test_block.sh")
    with open(script, "w") as f:
        f.write(script_of(block, prelude))
    env = dict(os.environ, DOCS_TEST_SELF=os.path.abspath(__file__), DOCS_TEST_BIN=binary,
               DOCS_TEST_STATE=os.path.join(scratch, ".docs_test_state"),
               DOCS_TEST_RUN_ARGS=block.directive[1] if block.directive and block.directive[0] == "run-args" else "")
    start = time.monotonic()
    proc = subprocess.Popen(["bash", script], cwd=scratch, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        output, _ = proc.communicate(timeout=BLOCK_TIMEOUT_S)
        timed_out = False
    except subprocess.TimeoutExpired:
        timed_out = True
    finally:
        # The block's servers (and anything else it left) are in its process group.
        for sig, wait in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 0.0)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            deadline = time.monotonic() + wait
            while time.monotonic() < deadline:
                try:
                    os.killpg(proc.pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.05)
    if timed_out:
        output, _ = proc.communicate()
    elapsed = time.monotonic() - start
    failure = None
    if timed_out:
        failure = f"{block.path}:{block.line}: the block took over {BLOCK_TIMEOUT_S} s"
    elif proc.returncode != 0:
        m = re.search(r"docs-test-failed-line (\d+) exit (\d+)", output)
        where, what, code = block.line, "(the block)", proc.returncode
        if m:
            # Script line k is the block's line k - 1 (the script's first line is the prelude).
            md_line, code = block.line + int(m.group(1)) - 1, int(m.group(2))
            for first, last, text in block.commands():
                if first <= md_line <= last:
                    where, what = first, text
                    break
        tail = "\n".join("    " + l for l in output.strip().split("\n")[-15:])
        failure = f"{block.path}:{where}: failed (exit {code}): {what}\n{tail}"
    return elapsed, failure


# --wrap: one `testbed` command of a block.

def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def set_option(args, name, value):
    if name in args:
        args[args.index(name) + 1] = value
    else:
        args += [name, value]


def set_key(args, key, value):
    """Replaces `--set key=...` (the value may follow --set or be glued to it) or appends it."""
    for i, a in enumerate(args):
        if a.startswith(key + "=") and i > 0:
            args[i] = f"{key}={value}"
            return
    args += ["--set", f"{key}={value}"]


SERVERS = {
    "virtual ur": r"rtde (?P<rtde>\d+) dashboard (?P<dashboard>\d+) primary \d+ secondary (?P<secondary>\d+)",
    "virtual abb": r"rws (?P<rws>\d+) egm-pc (?P<egm>\d+)",
    "virtual sensor": r"serial (?P<pty>\S+)",
    "console": r"console (?P<url>http://\S+)",
}


def start_server(binary, args, state_dir):
    kind = "console" if args[0] == "console" else " ".join(args[:2])
    if kind not in SERVERS:
        return subprocess.call([binary] + args, timeout=COMMAND_TIMEOUT_S)
    if kind == "virtual ur":
        for port in ("--rtde-port", "--dashboard-port", "--primary-port", "--secondary-port"):
            set_option(args, port, "0")
    elif kind == "virtual abb":
        set_option(args, "--rws-port", "0")
        set_option(args, "--egm-port", str(free_udp_port()))
    elif kind == "console":
        set_option(args, "--port", "0")
    if kind != "console" and "--duration" not in args:
        args += ["--duration", str(BLOCK_TIMEOUT_S)]  # a bound of its own, beside the group kill
    log = os.path.join(state_dir, kind.replace(" ", "_") + ".out")
    with open(log, "w") as out:
        server = subprocess.Popen([binary] + args, stdout=out, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + SERVER_START_TIMEOUT_S
    while time.monotonic() < deadline:
        with open(log) as f:
            text = f.read()
        m = re.search(SERVERS[kind], text)
        if m:
            with open(os.path.join(state_dir, kind.replace(" ", "_") + ".json"), "w") as f:
                json.dump(m.groupdict(), f)
            print(text.strip().split("\n")[0], flush=True)
            return 0
        if server.poll() is not None:
            print(f"docs test: `testbed {' '.join(args)}` exited {server.returncode} before "
                  f"naming its ports:\n{text}", file=sys.stderr)
            return 1
        time.sleep(0.05)
    print(f"docs test: `testbed {' '.join(args)}` printed no first line in "
          f"{SERVER_START_TIMEOUT_S} s", file=sys.stderr)
    return 1


def server_state(state_dir, kind):
    path = os.path.join(state_dir, kind.replace(" ", "_") + ".json")
    return json.load(open(path)) if os.path.exists(path) else None


def wrap(args):
    binary, state_dir = os.environ["DOCS_TEST_BIN"], os.environ["DOCS_TEST_STATE"]
    if args[:1] in (["virtual"], ["console"]) and "--help" not in args:
        return start_server(binary, args, state_dir)
    if args[:1] == ["run"] and "--help" not in args:
        if "--no-render" not in args:
            args.append("--no-render")
        args += shlex.split(os.environ.get("DOCS_TEST_RUN_ARGS", ""))
        ur = server_state(state_dir, "virtual ur")
        if ur and "devices.arm.backend=ur" in args:
            set_key(args, "devices.arm.ur.rtde_port", ur["rtde"])
            set_key(args, "devices.arm.ur.dashboard_port", ur["dashboard"])
            set_key(args, "devices.arm.ur.script_port", ur["secondary"])
        abb = server_state(state_dir, "virtual abb")
        if abb and "devices.arm.backend=abb" in args:
            set_key(args, "devices.arm.abb.rws_port", abb["rws"])
            set_key(args, "devices.arm.abb.egm_port", abb["egm"])
        sensor = server_state(state_dir, "virtual sensor")
        if sensor:
            args = [re.sub(r"^(devices\.\w+\.serial\.port=)/dev/pts/\d+$", r"\g<1>" + sensor["pty"], a)
                    for a in args]
    try:
        return subprocess.call([binary] + args, timeout=COMMAND_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        print(f"docs test: `testbed {' '.join(args)}` took over {COMMAND_TIMEOUT_S} s", file=sys.stderr)
        return 124


def main(argv):
    if argv[1:2] == ["--wrap"]:
        return wrap(argv[2:])
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    binary, source = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    files = argv[3:] or (["README.md"] + sorted(
        os.path.join("docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md")))
    blocks = [b for f in files for b in blocks_of(os.path.join(source, f), f) if b.has_commands() or b.runnable]
    failures, runnable, skipped = [], [], []
    for b in blocks:
        if b.runnable:
            runnable.append(b)
        elif b.directive and b.directive[0] == "skip" and b.directive[1]:
            skipped.append(b)
        else:
            failures.append(f"{b.path}:{b.line}: a block of commands neither marked `sh runnable` nor "
                            "excused by `<!-- docs-test: skip: REASON -->` on the line before it")
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="docs_commands_") as scratch:
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda ib: run_block(ib[1], binary, source, scratch, ib[0]),
                                    enumerate(runnable)))
    for b, (elapsed, failure) in zip(runnable, results):
        print(f"ran     {b.path}:{b.line}: {b.count()} commands, {elapsed:.1f} s"
              + (" FAILED" if failure else ""))
        if failure:
            failures.append(failure)
    for b in skipped:
        print(f"skipped {b.path}:{b.line}: {b.count()} commands: {b.directive[1]}")
    n_all = sum(b.count() for b in runnable + skipped)
    n_run = sum(b.count() for b in runnable)
    sys.stdout.flush()
    print(f"{len(runnable)} blocks run ({n_run} commands), {len(skipped)} skipped "
          f"({n_all - n_run} commands); {time.monotonic() - start:.1f} s wall", flush=True)
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
