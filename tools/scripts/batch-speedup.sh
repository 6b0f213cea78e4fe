#!/usr/bin/env bash
# Measures `glossa batch` over 40 renders (the example scores at ten rates) with --jobs 1 and
# --jobs N (default: the number of cores), checks the files are identical, prints the times
# and the speed-up. Usage: tools/scripts/batch-speedup.sh [PATH/TO/glossa] [N]
set -euo pipefail
G=$(realpath "${1:-build/tools/glossa}")
n=${2:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd); EX=${here%/tools*}/scores/examples  # the checkout: the folder holding tools/
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
for d in one many; do
  mkdir -p "$T/$d"; cp "$EX"/*.score "$T/$d/"
  for s in kak kik kuk longer; do for r in 0.8 0.9 1 1.1 1.25 1.5 1.75 2 2.5 3; do
    echo "{\"render\": \"$s.score\", \"rate\": $r, \"o\": \"out/${s}_$r.wav\"}"
  done; done >"$T/$d/jobs.jsonl"
done
seconds() { local t0 t1; t0=$(date +%s.%N); "$G" batch "$1" --jobs "$2" >/dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }
t1=$(seconds "$T/one/jobs.jsonl" 1)
tn=$(seconds "$T/many/jobs.jsonl" "$n")
for f in "$T/one/out"/*; do cmp -s "$f" "$T/many/out/$(basename "$f")" || { echo "files differ: $(basename "$f")"; exit 1; }; done
printf '40 renders: --jobs 1 %.2f s, --jobs %s %.2f s, speed-up %.2f (files identical)\n' "$t1" "$n" "$tn" "$(awk -v a="$t1" -v b="$tn" 'BEGIN { print a / b }')"
