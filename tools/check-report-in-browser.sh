#!/usr/bin/env bash
# Opens report pages in headless Chromium (Debian's chromium) and checks, from the page itself,
# that every image and video it names loaded and that it fits a 1280 px wide window; keeps a
# screenshot of each next to it (NAME.png in SHOT_DIR). Exit 77 (a skip for ctest) when Chromium
# is not installed or cannot start. Usage: check-report-in-browser.sh SHOT_DIR PAGE.html...
set -euo pipefail
shots="${1:?usage: check-report-in-browser.sh SHOT_DIR PAGE.html...}"
shift
browser="$(command -v chromium || true)"
if [[ -z "$browser" ]]; then
  echo "SKIP: chromium is not installed (make test installs it)"
  exit 77
fi
mkdir -p "$shots"
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
# The flags of a closed network: no background connections, no first-run work.
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$profile" --allow-file-access-from-files --window-size=1280,2000
       --virtual-time-budget=10000)
if ! timeout 60 "$browser" "${flags[@]}" --dump-dom about:blank > /dev/null 2>&1; then
  echo "SKIP: chromium does not start here"
  exit 77
fi
status=0
for page in "$@"; do
  url="file://$(realpath "$page")"
  dom="$(timeout 120 "$browser" "${flags[@]}" --dump-dom "$url" 2> /dev/null)"
  check="$(grep -o '<p id="load-check"[^>]*>[^<]*' <<< "$dom" || true)"
  name="$(basename "$(dirname "$page")")_$(basename "$page" .html)"
  timeout 120 "$browser" "${flags[@]}" --screenshot="$shots/$name.png" "$url" > /dev/null 2>&1 || true
  if ! grep -q 'data-result="ok"' <<< "$check"; then
    echo "FAIL: $page: ${check:-no load check in the page}"
    status=1
    continue
  fi
  width="$(grep -o 'data-width="[0-9]*"' <<< "$check" | grep -o '[0-9]*')"
  if [[ -z "$width" ]] || (( width > 1280 )); then
    echo "FAIL: $page: $width px wide, more than a 1280 px window"
    status=1
    continue
  fi
  echo "ok: $page: ${check##*>} media loaded, $width px wide (screenshot $shots/$name.png)"
done
exit "$status"
