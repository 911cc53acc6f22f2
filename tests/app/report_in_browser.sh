#!/usr/bin/env bash
# report.html in a real browser: a short rendered run (video, stills, paper), a force run and a
# comparison of two runs (the force study's page, 25 s to make, is checked by hand with
# tools/check-report-in-browser.sh SHOTS renders/force_study/report.html), each opened in headless Chromium, which says from the page whether
# every image and video loaded and whether it fits 1280 px. Screenshots stay in OUT/shots.
# Usage: report_in_browser.sh TESTBED SOURCE_DIR OUT
set -euo pipefail
testbed="$1" source="$2" out="$3"
rm -rf "$out"
mkdir -p "$out"
"$testbed" run "$source/scenarios/demo.yaml" --out "$out/hold" --set task.type=hold \
  --set task.hold_s=0.5 --set outputs.render.fps=10 --set outputs.render.png_fps=4 \
  --set outputs.render.width_px=320 --set outputs.render.height_px=240 > /dev/null
"$testbed" run "$source/scenarios/irb120_force_step.yaml" --no-render --out "$out/force" > /dev/null
"$testbed" compare "$out/hold" "$out/force" --out "$out/compare" > /dev/null
bash "$source/tools/check-report-in-browser.sh" "$out/shots" "$out/hold/report.html" \
  "$out/force/report.html" "$out/compare/comparison.html"
