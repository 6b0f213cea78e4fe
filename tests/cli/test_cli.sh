#!/usr/bin/env bash
# Command-line contracts of `glossa` (issue texts): --help everywhere, output formats, and bad
# input → one line `FILE:LINE: problem` on stderr, exit status 2, no output file.
# Usage: test_cli.sh PATH/TO/glossa      Prints 'N passed, N failed'; exit 1 on any failure.
set -u
G=${1:?usage: test_cli.sh GLOSSA}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
pass=0; fail=0
ok()  { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }

for sub in "" transfer tube; do
  if "$G" $sub --help >"$T/help" 2>&1 && grep -q -i "usage" "$T/help"; then ok; else bad "glossa $sub --help"; fi
done

# A good uniform tube: formants CSV with the contract's header and 5 rows.
{ echo "length_cm,area_cm2"; for i in $(seq 44); do echo "0.396825,3"; done; } >"$T/uni.csv"
"$G" transfer "$T/uni.csv" --lossless --spectrum "$T/spec.csv" >"$T/f.csv" 2>"$T/err"
[ "$(head -1 "$T/f.csv")" = "formant,frequency_hz,bandwidth_hz" ] && [ "$(wc -l <"$T/f.csv")" -eq 6 ] && ok || bad "transfer output format"
awk -F, 'NR==2 { exit !($2 > 498.6 && $2 < 503.6) }' "$T/f.csv" && ok || bad "transfer F1 of the uniform tube"
[ "$(head -1 "$T/spec.csv")" = "frequency_hz,magnitude_db" ] && ok || bad "spectrum header"
"$G" tube "$T/uni.csv" -o "$T/uni.wav" --duration 0.2 && [ -s "$T/uni.wav" ] && ok || bad "tube writes a WAV"
if command -v soxi >/dev/null; then
  [ "$(soxi -s "$T/uni.wav")" = 8820 ] && [ "$(soxi -b "$T/uni.wav")" = 16 ] && ok || bad "tube WAV: 0.2 s, 16-bit"
fi
"$G" tube "$T/uni.csv" -o "$T/fs.wav" --duration 0.1 --fs 16000 && ok || bad "tube --fs"

# A sequence: duration is the sequence's.
{ echo "time_s,length_cm,area_cm2"; for t in 0 0.3; do for i in $(seq 20); do echo "$t,0.85,$([ $t = 0 ] && echo 3 || echo 1.5)"; done; done; } >"$T/seq.csv"
"$G" tube "$T/seq.csv" -o "$T/seq.wav" && ok || bad "tube of a sequence"
if command -v soxi >/dev/null; then [ "$(soxi -s "$T/seq.wav")" = 13230 ] && ok || bad "sequence duration 0.3 s"; fi

# Bad inputs: name, content, expected line.
check_bad() {  # name line content
  local name=$1 line=$2; shift 2
  printf "%b" "$*" >"$T/$name.csv"
  for cmd in transfer tube; do
    rm -f "$T/out.wav" "$T/out.spec"
    if [ $cmd = transfer ]; then "$G" transfer "$T/$name.csv" --spectrum "$T/out.spec" >/dev/null 2>"$T/err"; else "$G" tube "$T/$name.csv" -o "$T/out.wav" 2>"$T/err"; fi
    local rc=$?
    if [ $rc -ne 2 ]; then bad "$cmd $name: exit $rc, expected 2"; continue; fi
    if [ "$(wc -l <"$T/err")" -ne 1 ] || ! grep -qE "^$T/$name.csv:$line: " "$T/err"; then bad "$cmd $name: stderr '$(cat "$T/err")'"; continue; fi
    if [ -e "$T/out.wav" ] || [ -e "$T/out.spec" ] || ls "$T" | grep -q "tmp[0-9]"; then bad "$cmd $name: output file left behind"; continue; fi
    ok
  done
}
check_bad empty 0 ""
check_bad noheader 1 "1,2\n3,4\n"
check_bad unknown_header 1 "length_cm,area_mm2\n1,2\n1,2\n"
check_bad missing_column 1 "length_cm\n1\n1\n"
check_bad non_numeric 3 "length_cm,area_cm2\n1,2\n1,abc\n"
check_bad nan 3 "length_cm,area_cm2\n1,2\n1,nan\n"
check_bad zero_length 2 "length_cm,area_cm2\n0,2\n1,2\n"
check_bad negative_length 3 "length_cm,area_cm2\n1,2\n-1,2\n"
check_bad negative_area 2 "length_cm,area_cm2\n1,-2\n1,2\n"
check_bad one_section 2 "length_cm,area_cm2\n1,2\n"
check_bad decreasing_time 4 "time_s,length_cm,area_cm2\n0.5,1,2\n0.5,1,2\n0.2,1,2\n0.2,1,2\n"
check_bad binary 1 "length_cm,area_cm2\n\x00\x01\x02\n"
# Missing file.
rm -f "$T/out.wav"
"$G" tube "$T/nonexistent.csv" -o "$T/out.wav" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -qE "^$T/nonexistent.csv:0: " "$T/err" && [ ! -e "$T/out.wav" ] && ok || bad "missing file: exit $rc '$(cat "$T/err")'"
# Unknown option → usage error, exit 2.
"$G" transfer "$T/uni.csv" --bogus >/dev/null 2>&1; [ $? -eq 2 ] && ok || bad "unknown option exit status"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
