#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each for a bounded time on its
# seed corpus. Exits non-zero on any crash; the crashing input is left in fuzz/regressions/ so
# it can be committed as a regression case (tests/scenario/fuzz_regression_test.cc replays it).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-60}"
build="${FUZZ_BUILD:-build-fuzz}"
if [[ ! -f "$build/build.ninja" ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTESTBED_FUZZ=ON -DTESTBED_BUILD_TESTS=OFF -DTESTBED_BUILD_BENCH=OFF -DTESTBED_UNITY_BUILD=OFF \
    > /dev/null
fi
targets=(scenario_fuzzer set_override_fuzzer sweep_file_fuzzer primary_fuzzer dashboard_fuzzer
         rtde_fuzzer arduino_fuzzer optoforce_fuzzer console_request_fuzzer egm_fuzzer
         rws_fuzzer image_header_fuzzer replay_log_fuzzer)
cmake --build "$build" --target "${targets[@]}"
mkdir -p fuzz/regressions
# The full time goes to the targets whose parser changed: a source file of the target (from the
# fuzz build's own graph, with the header beside each), or its seeds, touched by a commit within
# FUZZ_RECENT_HOURS (6) of the newest one, the work a CI run checks. The others get
# FUZZ_SECONDS_UNCHANGED (8): enough to replay their corpus and mutate it a little, since their
# code is the one that already survived full runs. FUZZ_SECONDS_UNCHANGED=$seconds fuzzes all
# alike.
full_seconds="$seconds"
unchanged_seconds="${FUZZ_SECONDS_UNCHANGED:-8}"
recent_hours="${FUZZ_RECENT_HOURS:-6}"
changed=""
if git rev-parse --git-dir > /dev/null 2>&1; then
  newest=$(git log -1 --format=%ct)
  changed=$(git log --since="@$((newest - recent_hours * 3600))" --name-only --format= | sort -u)
fi
target_changed() {
  local t="$1" f
  [[ -z "$changed" ]] && return 0  # no history to tell: fuzz it fully
  while read -r f; do
    f="${f#"$PWD/"}"
    [[ "$f" == *.cc ]] || continue
    grep -qxF "$f" <<< "$changed" && return 0
    grep -qxF "${f%.cc}.h" <<< "$changed" && return 0
  done < <(ninja -C "$build" -t inputs "fuzz/$t" 2> /dev/null | sed "s|^\.\./||; s|^$PWD/||")
  grep -q "^fuzz/corpus/${t%_fuzzer}/\|^fuzz/$t.cc\$" <<< "$changed"
}
for t in "${targets[@]}"; do
  corpus_name="${t%_fuzzer}"
  work="$build/fuzz-corpus/$corpus_name"
  mkdir -p "$work"
  seconds="$unchanged_seconds"
  if target_changed "$t"; then seconds="$full_seconds"; fi
  echo "fuzz: $t for ${seconds}s"
  # Mutations go to a scratch corpus in the build folder; the seeds in the repository stay as
  # they are. -detect_leaks=0: yaml-cpp's own static caches are not ours to fix.
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="fuzz/regressions/${corpus_name}-" "$work" "fuzz/corpus/$corpus_name" \
    2>&1 | tail -n 12
done
