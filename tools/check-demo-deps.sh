#!/usr/bin/env bash
# `make demo` builds the testbed binary only: checks in the build graph that nothing the testbed
# target depends on (recursively) is a test, a benchmark, or links GoogleTest / Google Benchmark.
# Usage: check-demo-deps.sh BUILD_DIR
set -euo pipefail
build="${1:?usage: check-demo-deps.sh BUILD_DIR}"
inputs="$(ninja -C "$build" -t inputs testbed)"
count="$(grep -c . <<< "$inputs")"
if (( count < 50 )); then
  echo "check-demo-deps: only $count inputs for testbed: is $build a Ninja build?" >&2
  exit 1
fi
if bad="$(grep -E '(^|/)(tests|bench)/|gtest|gmock|libbenchmark' <<< "$inputs")"; then
  echo "the demo's target depends on test or benchmark code:" >&2
  echo "$bad" >&2
  exit 1
fi
echo "testbed: $count build inputs, none a test or a benchmark"
