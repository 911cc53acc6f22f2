#!/usr/bin/env bash
# Writes tools/ctest_costs.txt from a build tree's measured test costs: the tests over 1 s, the
# slowest first. tests/CMakeLists.txt seeds a fresh build tree with it, so that `ctest -j` starts
# the long end-to-end tests first instead of last (on a clean clone ctest has no costs of its
# own and runs in declaration order, leaving one core idle behind a late 70 s test).
# Usage: tools/ctest_cost_seed.sh BUILD_DIR (a sanitizer build's figures are the safe choice).
set -euo pipefail
costs="${1:?usage: ctest_cost_seed.sh BUILD_DIR}/Testing/Temporary/CTestCostData.txt"
out="$(cd "$(dirname "$0")" && pwd)/ctest_costs.txt"
awk 'NF == 3 && $3 > 1.0 { print $1, 1, $3 }' "$costs" | sort -k3 -g -r > "$out.tmp"
{ cat "$out.tmp"; echo "---"; } > "$out"
rm -f "$out.tmp"
echo "ctest_cost_seed: $(($(wc -l < "$out") - 1)) tests in $out"
