#!/usr/bin/env bash
# Installs the Debian packages that are missing: tools/debian-packages.txt (what the testbed is
# built against: `make demo`), and with --test also tools/debian-packages-test.txt (tests,
# benchmarks, quality gates: `make test`, `make check`). Uses sudo when not root. Idempotent:
# does nothing when everything is installed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
lists=("$here/debian-packages.txt")
if [[ "${1:-}" == "--test" ]]; then lists+=("$here/debian-packages-test.txt"); fi
mapfile -t wanted < <(cat "${lists[@]}" | grep -v -E '^\s*(#|$)')
missing=()
for pkg in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
