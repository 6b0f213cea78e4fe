#!/usr/bin/env bash
# The malformed-input corpus (cases.tsv) against every reader of `glossa`: each case must exit
# 2 with exactly one line `FILE:LINE[:COL]: problem` naming the file, create no file at all (not
# even a temporary one), and leave an existing output untouched.
# Usage: run.sh PATH/TO/glossa      Prints 'N passed, N failed'; exit 1 on any failure.
set -u
G=${1:?usage: run.sh GLOSSA}
HERE=$(cd "$(dirname "$0")" && pwd)
S=$(mktemp -d); trap 'chmod -R u+rwx "$S"; rm -rf "$S"' EXIT
cp -r "$HERE" "$S/corpus"; C=$S/corpus; mkdir "$S/o" "$S/h"   # h: this script's own files
K=$HERE/../../scores/examples/kak.score
pass=0; fail=0
bad() { fail=$((fail+1)); echo "FAIL: $*"; }

# The command that reads a file of each kind, with its outputs in $S/o. A bad input must be
# refused at once: a run longer than GLOSSA_CASE_TIMEOUT seconds (60) is killed and fails.
limit=${GLOSSA_CASE_TIMEOUT:-60}
glossa() { timeout "$limit" "$G" "$@"; }
run_reader() {  # reader file
  case $1 in
    score)    glossa render "$2" -o "$S/o/out.wav" --textgrid "$S/o/out.tg" --formants "$S/o/out.f" ;;
    transfer) glossa transfer "$2" --spectrum "$S/o/out.spec" ;;
    tube)     glossa tube "$2" -o "$S/o/out.wav" ;;
    commands) glossa simulate "$2" -o "$S/o/out.csv" --contours "$S/o/out.c" ;;
    model)    glossa model --model "$2" --svg "$S/o/out.svg" ;;
    targets)  glossa render "$K" --targets "$2" -o "$S/o/out.wav" ;;
    suite)    glossa check "$2" --junit "$S/o/out.xml" ;;
    audio)    glossa formants "$2" -o "$S/o/out.csv" ;;
    jobs)     glossa batch "$2" ;;
    formants) glossa plot --wav "$S/h/plot.wav" --formants "$2" -o "$S/o/out.svg" --png "$S/o/out.png" ;;
  esac
}
outputs() { echo out.wav out.tg out.f out.spec out.csv out.c out.svg out.xml out.png; }

# One run: exit 2, one line on stderr naming FILE:LINE, and the folder unchanged.
expect_error() {  # reader file line label
  local before after rc
  before=$(cd "$S" && find . -path ./h -prune -o -print | sort)
  run_reader "$1" "$2" >"$S/h/stdout" 2>"$S/h/err"; rc=$?
  after=$(cd "$S" && find . -path ./h -prune -o -print | sort)
  if [ $rc -ne 2 ]; then bad "$4: exit $rc, expected 2: $(head -c 300 "$S/h/err")"; return 1; fi
  if [ "$(wc -l <"$S/h/err")" -ne 1 ] || ! grep -qE "^$(printf '%s' "$2" | sed 's/[.[\*^$]/\\&/g'):$3(:[0-9]+)?: " "$S/h/err"; then
    bad "$4: expected one line '$2:$3: …', got '$(head -c 300 "$S/h/err")'"; return 1; fi
  if [ "$before" != "$after" ]; then bad "$4: files created: $(diff <(echo "$before") <(echo "$after") | grep '^>' | tr '\n' ' ')"; return 1; fi
  if [ -s "$S/h/stdout" ]; then bad "$4: wrote on standard output"; return 1; fi
}

check_case() {  # reader file line
  local label="$1 $(basename "$2")"
  expect_error "$1" "$2" "$3" "$label" || return
  # Again with every output present: each must keep its bytes.
  for o in $(outputs); do echo "existing $o" >"$S/o/$o"; done
  expect_error "$1" "$2" "$3" "$label (outputs present)" && \
  for o in $(outputs); do [ "$(cat "$S/o/$o")" = "existing $o" ] || { bad "$label: existing $o changed"; break; }; done
  local ok=$?
  rm -f "$S"/o/*
  [ $ok -eq 0 ] && pass=$((pass+1))
}

# The sound `plot --formants` draws the formants over (in h/: not an output).
glossa tube "$HERE/../../acoustics/examples/two_tube_a.csv" -o "$S/h/plot.wav" --duration 0.1 --no-noise || bad "making a WAV"
while read -r reader file line; do
  case $reader in ''|\#*) continue ;; esac
  if [ "$reader" = areas ]; then  # both readers of area functions
    check_case transfer "$C/$file" "$line"; check_case tube "$C/$file" "$line"
  else
    check_case "$reader" "$C/$file" "$line"
  fi
done <"$HERE/cases.tsv"

# Missing files, directories and names the system refuses (a name of 300 characters, beyond
# NAME_MAX; a path through a file), for every reader (line 0).
long_name=$(printf 'x%.0s' $(seq 300))
for reader in score transfer tube commands model targets suite audio jobs formants; do
  check_case $reader "$S/nowhere/missing.file" 0
  mkdir -p "$S/dir.in"; check_case $reader "$S/dir.in" 0
  check_case $reader "$S/$long_name.in" 0
  check_case $reader "$K/through.in" 0
done
# Unreadable files (not testable as root, who reads everything).
if [ "$(id -u)" != 0 ]; then
  printf '0 0.1 _\n' >"$C/unreadable.score"; chmod 000 "$C/unreadable.score"
  check_case score "$C/unreadable.score" 0
fi

# Sound files, made here from a good one: they are binary.
glossa tube "$HERE/../../acoustics/examples/two_tube_a.csv" -o "$S/h/good.wav" --duration 0.2 --no-noise || bad "making a WAV"
A=$C/audio; mkdir -p "$A"
: >"$A/empty.wav"
printf 'RIFF\x24\x00\x00\x00WAVEthis is not a sound\n' >"$A/text.wav"
head -c 30 "$S/h/good.wav" >"$A/cut_header.wav"
head -c 44 "$S/h/good.wav" >"$A/no_frames.wav"                 # a header, no sample
head -c 46 "$S/h/good.wav" >"$A/one_frame.wav"                 # declares 0.2 s, holds one sample
{ head -c 40 "$S/h/good.wav"; printf '\xf0\xff\xff\x7f'; head -c 100 "$S/h/good.wav" | tail -c 56; } >"$A/huge_size.wav"
glossa tube "$HERE/../../acoustics/examples/two_tube_a.csv" -o "$S/h/float.wav" --duration 0.1 --float --no-noise
{ head -c 1000 "$S/h/float.wav"; printf '\x00\x00\xc0\x7f'; tail -c +1005 "$S/h/float.wav"; } >"$A/nan.wav"
for f in empty text cut_header no_frames one_frame huge_size nan; do check_case audio "$A/$f.wav" 0; done

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
