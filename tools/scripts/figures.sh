#!/usr/bin/env bash
# Regenerates the README's figures in docs/figures/ from glossa itself: /kak/ rendered at the
# normal and twice the rate, then one figure of each kind — `render --svg` (contours, walls,
# trajectories), `plot --wav` (spectrogram, formants, segments), `plot --areas`, `plot --motion`,
# `plot --compare` (rate 1 against rate 2), `model --svg` — converted to PNG by rsvg-convert, and
# a screenshot of the `render --html` viewer taken by its headless-Chromium test.
#   tools/scripts/figures.sh [BUILD_DIR]     (default: build; the glossa target is built if needed)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); cd "${here%/tools*}"  # the checkout: the folder holding tools/
B=${1:-build}
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$B" --target glossa -j"$(nproc)" >/dev/null
G=$B/tools/glossa
F=docs/figures
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
K=scores/examples/kak.score
"$G" render "$K" -o "$T/kak.wav" --svg "$T/kak_tract.svg" --html "$T/kak.html" --formants "$T/kak_formants.csv" \
  --areas "$T/kak_areas.csv" --motion "$T/kak_motion.csv" --contours "$T/kak_contours.csv" \
  --textgrid "$T/kak.TextGrid" --progress 1000 2>/dev/null
"$G" render "$K" -o "$T/kak2.wav" --rate 2 --contours "$T/kak2_contours.csv" --textgrid "$T/kak2.TextGrid" \
  --progress 1000 2>/dev/null
rsvg-convert -f png -o "$F/kak_tract.png" "$T/kak_tract.svg"
"$G" plot --wav "$T/kak.wav" --formants "$T/kak_formants.csv" --textgrid "$T/kak.TextGrid" \
  --title "kak.wav: spectrogram and exact formants" -o "$T/s.svg" --png "$F/kak_spectrogram.png"
"$G" plot --areas "$T/kak_areas.csv" --title "kak: area function over time" -o "$T/a.svg" --png "$F/kak_areas.png"
"$G" plot --motion "$T/kak_motion.csv" --title "kak: landmarks" -o "$T/m.svg" --png "$F/kak_motion.png"
"$G" plot --compare "$T/kak_contours.csv" "$T/kak2_contours.csv" --textgrid "$T/kak.TextGrid" "$T/kak2.TextGrid" \
  --labels "kak, rate 1" "kak, rate 2" -o "$T/c.svg" --png "$F/kak_rate_compare.png"
"$G" model --svg "$T/model.svg" >/dev/null
rsvg-convert -f png -o "$F/model.png" "$T/model.svg"
node tests/viewer/test_viewer.mjs "$T/kak.html" "$T/kak.wav" "$F/kak_viewer.png" >/dev/null
ls -l "$F"/*.png | awk '{print $5, $9}'
