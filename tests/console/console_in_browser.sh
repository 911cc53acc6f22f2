#!/usr/bin/env bash
# The console's page in a real browser: `testbed console --port 0` on a scenarios folder with a
# fingerprint program and a drawing; headless Chromium opens the page with the token and
# ?autostart=, which selects the scenario, fills the operator's fields and presses the page's
# own Start button; console_in_browser.py then reads from the page (DevTools protocol) that the
# force chart got points, the capture gallery filled (or the paper got ink) and the run ended
# with exit 0 and a report link. Screenshots stay in OUT/shots. Exit 77 (a skip for ctest) only
# where Chromium is not installed or cannot start.
# Usage: console_in_browser.sh TESTBED SOURCE_DIR OUT
set -euo pipefail
testbed="$1" source="$2" out="$3"
browser="$(command -v chromium || true)"
if [[ -z "$browser" ]]; then
  echo "SKIP: chromium is not installed (make test installs it)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out/scenarios" "$out/shots"
profile="$(mktemp -d)"
console_pid=""
cleanup() {
  if [[ -n "$console_pid" ]]; then
    kill -INT "$console_pid" 2> /dev/null || true
    for _ in $(seq 100); do kill -0 "$console_pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$console_pid" 2> /dev/null || true
  fi
  rm -rf "$profile" 2> /dev/null || true
}
trap cleanup EXIT
if ! timeout 60 "$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$profile" \
    --dump-dom about:blank > /dev/null 2>&1; then
  echo "SKIP: chromium does not start here"
  exit 77
fi
# The scenarios: a thesis program as shipped, and the demo square without its video (the page's
# paper view draws the ink; rendering would only slow the test).
cp "$source/scenarios/fingerprint_program_2.yaml" "$out/scenarios/"
sed -e 's/^name: demo/name: console_demo/' -e 's/^    enabled: true/    enabled: false/' \
  "$source/scenarios/demo.yaml" > "$out/scenarios/console_demo.yaml"
"$testbed" console --port 0 --scenarios "$out/scenarios" --runs "$out/runs" \
  > "$out/console.txt" 2>&1 &
console_pid=$!
url=""
for _ in $(seq 200); do
  url="$(grep -o 'http://[^ ]*token=[0-9a-f]*' "$out/console.txt" || true)"
  [[ -n "$url" ]] && break
  sleep 0.1
done
if [[ -z "$url" ]]; then
  echo "FAIL: the console printed no URL:"
  cat "$out/console.txt"
  exit 1
fi
echo "console at $url"
# Two sensors, two presses each: four captures, enough to toggle through.
fp_params='%7B%22sensor_order%22%3A%5B%22jig%22%2C%22ome_phone%22%5D%2C%22repeats%22%3A2%7D'
status=0
timeout 500 python3 "$source/tests/console/console_in_browser.py" "$browser" "$profile" \
  "$out/shots" \
  "fingerprint=$url&autostart=fingerprint_program_2&params=$fp_params=captures" \
  "drawing=$url&autostart=console_demo=ink" || status=$?
if (( status != 0 )); then
  echo "console output:"
  tail -n 20 "$out/console.txt"
fi
exit "$status"
