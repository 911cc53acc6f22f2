#!/usr/bin/env bash
# Every source file compiles on its own: g++ -fsyntax-only on each .cc with its own compile
# command, from a tree configured file by file (build-files/, configure only: nothing is built
# there but the generated protobuf headers). The builds compile in unity batches, where a file
# may lean on what an earlier file of its batch included; this catches that, at about a third of
# the cost of compiling every file (no code generation). Also the compile commands `make tidy`
# reads. Usage: check-standalone.sh [TREE] [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
tree="${1:-build-files}"
jobs="${2:-$(nproc)}"
if [[ ! -f "$tree/build.ninja" ]]; then
  cmake -S . -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTESTBED_UNITY_BUILD=OFF \
    -DTESTBED_BUILD_BENCH=ON -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > /dev/null
fi
# The headers protoc writes (protocols/egm): the only generated sources.
mapfile -t generated < <(ninja -C "$tree" -t targets all | sed -n 's/^\([^:]*\.pb\.h\): .*/\1/p')
if ((${#generated[@]})); then ninja -C "$tree" "${generated[@]}" > /dev/null; fi
# Which files: those that changed in a commit within STANDALONE_RECENT_HOURS (6) of the newest,
# with every .cc that reaches one of them through the project's own #include "..." lines (the
# headers of the system and of Debian's packages do not change between two commits). Every
# file when there is no history to tell, or with STANDALONE_ALL=1.
changed=""
if [[ -z "${STANDALONE_ALL:-}" ]] && git rev-parse --git-dir > /dev/null 2>&1; then
  newest=$(git log -1 --format=%ct)
  changed=$(git log --since="@$((newest - ${STANDALONE_RECENT_HOURS:-6} * 3600))" --name-only \
    --format= | sort -u)
fi
CHANGED="$changed" python3 - "$tree/compile_commands.json" "$jobs" << 'PY'
import concurrent.futures, json, os, re, shlex, subprocess, sys
root = os.getcwd()
entries = [e for e in json.load(open(sys.argv[1]))
           if e["file"].endswith(".cc") and "/_deps/" not in e["file"]]
changed = {f for f in os.environ.get("CHANGED", "").split() if f}
if changed:
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    def includes(path):
        try:
            text = open(os.path.join(root, path), errors="replace").read()
        except OSError:
            return []
        return include.findall(text)
    memo = {}
    def reaches(path, seen=()):
        if path in memo:
            return memo[path]
        if path in changed:
            memo[path] = True
            return True
        hit = False
        for inc in includes(path):
            if inc not in seen and os.path.exists(os.path.join(root, inc)):
                if reaches(inc, seen + (path,)):
                    hit = True
                    break
        memo[path] = hit
        return hit
    everything = len(entries)
    entries = [e for e in entries if reaches(os.path.relpath(e["file"], root))]
    print(f"standalone: {len(entries)} of {everything} files changed or include a changed header")
def check(e):
    args = shlex.split(e["command"])
    if "-o" in args:
        i = args.index("-o"); del args[i:i + 2]
    args = [a for a in args if a != "-c"] + ["-fsyntax-only"]
    r = subprocess.run(args, cwd=e["directory"], capture_output=True, text=True)
    return e["file"], r.returncode, r.stderr
failed = 0
with concurrent.futures.ThreadPoolExecutor(int(sys.argv[2])) as pool:
    for file, rc, err in pool.map(check, entries):
        if rc != 0:
            failed += 1
            print(f"standalone: {os.path.relpath(file)} does not compile on its own:\n{err}")
print(f"standalone: {len(entries) - failed} of {len(entries)} files compile on their own")
sys.exit(1 if failed else 0)
PY
