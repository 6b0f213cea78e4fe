#!/usr/bin/env bash
# Command-line contracts of `glossa`: --help everywhere, output formats, and bad input → one
# line `FILE:LINE: problem` on stderr, exit status 2, no output file. Checks use sox and Praat
# (tools/scripts/install-deps.sh installs them); without them the test fails rather than skip checks.
# Usage: test_cli.sh PATH/TO/glossa      Prints 'N passed, N failed'; exit 1 on any failure.
set -u
G=${1:?usage: test_cli.sh GLOSSA}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
pass=0; fail=0
ok()  { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
for tool in sox soxi praat; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is not installed (bash tools/scripts/install-deps.sh)"; exit 1; }
done
# The bad-input contract: exit status 2 and one line on stderr ($T/err) starting `FILE:LINE: `.
input_error() {  # rc file line
  [ "$1" -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -qE "^$2:$3: " "$T/err"
}

for sub in "" transfer tube formants model simulate render check fit batch plot; do
  if "$G" $sub --help >"$T/help" 2>&1 && grep -q -i "usage" "$T/help"; then ok; else bad "glossa $sub --help"; fi
done

# A good uniform tube: formants CSV with the contract's header and 5 rows.
{ echo "length_cm,area_cm2"; for i in $(seq 44); do echo "0.396825,3"; done; } >"$T/uni.csv"
"$G" transfer "$T/uni.csv" --lossless --spectrum "$T/spec.csv" >"$T/f.csv" 2>"$T/err"
[ "$(head -1 "$T/f.csv")" = "formant,frequency_hz,bandwidth_hz" ] && [ "$(wc -l <"$T/f.csv")" -eq 6 ] && ok || bad "transfer output format"
awk -F, 'NR==2 { exit !($2 > 498.6 && $2 < 503.6) }' "$T/f.csv" && ok || bad "transfer F1 of the uniform tube"
[ "$(head -1 "$T/spec.csv")" = "frequency_hz,magnitude_db" ] && ok || bad "spectrum header"
"$G" tube "$T/uni.csv" -o "$T/uni.wav" --duration 0.2 && [ -s "$T/uni.wav" ] && ok || bad "tube writes a WAV"
[ "$(soxi -s "$T/uni.wav")" = 8820 ] && [ "$(soxi -b "$T/uni.wav")" = 16 ] && ok || bad "tube WAV: 0.2 s, 16-bit"
"$G" tube "$T/uni.csv" -o "$T/fs.wav" --duration 0.1 --fs 16000 && ok || bad "tube --fs"

# A sequence: duration is the sequence's.
{ echo "time_s,length_cm,area_cm2"; for t in 0 0.3; do for i in $(seq 20); do echo "$t,0.85,$([ $t = 0 ] && echo 3 || echo 1.5)"; done; done; } >"$T/seq.csv"
"$G" tube "$T/seq.csv" -o "$T/seq.wav" && ok || bad "tube of a sequence"
[ "$(soxi -s "$T/seq.wav")" = 13230 ] && ok || bad "sequence duration 0.3 s"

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
check_bad nasal_port_negative 3 "length_cm,area_cm2,nasal_port_cm2\n1,2,0\n1,2,-0.5\n1,2,0\n"
check_bad nasal_port_twice 3 "length_cm,area_cm2,nasal_port_cm2\n1,2,0.5\n1,2,0.5\n1,2,0\n"
check_bad nasal_port_at_lips 3 "length_cm,area_cm2,nasal_port_cm2\n1,2,0\n1,2,0.5\n"

# The nasal port: --nasal-port CM2 --nasal-port-at CM, or the file's nasal_port_cm2 column (the
# same tract either way); a closed port (0) is the unbranched tract, byte for byte.
{ echo "length_cm,area_cm2,nasal_port_cm2"; for i in $(seq 44); do echo "0.396825,3,$([ $i = 22 ] && echo 0.5 || echo 0)"; done; } >"$T/uni_nasal.csv"
"$G" transfer "$T/uni.csv" --nasal-port 0.5 --nasal-port-at 8.73015 --zeros "$T/z_opt.csv" >"$T/f_opt.csv" && ok || bad "transfer --nasal-port"
"$G" transfer "$T/uni_nasal.csv" --zeros "$T/z_file.csv" >"$T/f_file.csv" && ok || bad "transfer of a nasal_port_cm2 file"
cmp -s "$T/f_opt.csv" "$T/f_file.csv" && cmp -s "$T/z_opt.csv" "$T/z_file.csv" && ok || bad "--nasal-port and the column differ"
[ "$(head -1 "$T/z_file.csv")" = "antiresonance,frequency_hz,bandwidth_hz" ] && awk -F, 'NR==2 { exit !($2 > 0) }' "$T/z_file.csv" && ok || bad "--zeros CSV"
"$G" transfer "$T/uni.csv" >"$T/f_plain.csv"; "$G" transfer "$T/uni_nasal.csv" --nasal-port 0 --zeros "$T/z_closed.csv" >"$T/f_closed.csv"
cmp -s "$T/f_plain.csv" "$T/f_closed.csv" && [ "$(awk -F, 'NR>1 && $2 != ""' "$T/z_closed.csv" | wc -l)" -eq 0 ] && ok || bad "a closed port is the oral tract"
"$G" tube "$T/uni.csv" -o "$T/plain.wav" --duration 0.2; "$G" tube "$T/uni_nasal.csv" -o "$T/closed.wav" --duration 0.2 --nasal-port 0
cmp -s "$T/plain.wav" "$T/closed.wav" && ok || bad "tube: a closed port changes the sound"
"$G" tube "$T/uni_nasal.csv" -o "$T/nasal.wav" --duration 0.2 && ! cmp -s "$T/plain.wav" "$T/nasal.wav" && ok || bad "tube: an open port changes nothing"
for opt in "--nasal-port 0.5" "--nasal-port-at 5" "--nasal-port 0.5 --nasal-port-at 40"; do
  rm -f "$T/out.wav"; "$G" tube "$T/uni.csv" -o "$T/out.wav" $opt 2>"$T/err"; rc=$?
  input_error $rc "$T/uni.csv" 0 && [ ! -e "$T/out.wav" ] && ok || bad "tube $opt: exit $rc '$(cat "$T/err")'"
done
# Missing file.
rm -f "$T/out.wav"
"$G" tube "$T/nonexistent.csv" -o "$T/out.wav" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -qE "^$T/nonexistent.csv:0: " "$T/err" && [ ! -e "$T/out.wav" ] && ok || bad "missing file: exit $rc '$(cat "$T/err")'"
# Unknown option → usage error, exit 2.
"$G" transfer "$T/uni.csv" --bogus >/dev/null 2>&1; [ $? -eq 2 ] && ok || bad "unknown option exit status"

# formants: the contract's CSV header; bad sound files → FILE:0: …, exit 2, no output.
"$G" formants "$T/uni.wav" -o "$T/uni_f.csv" && [ "$(head -1 "$T/uni_f.csv")" = "time_s,intensity_db,F1_hz,B1_hz,F2_hz,B2_hz,F3_hz,B3_hz,F4_hz,B4_hz,F5_hz,B5_hz" ] && ok || bad "formants CSV header"
[ "$(wc -l <"$T/uni_f.csv")" -gt 10 ] && ok || bad "formants frames"
"$G" formants "$T/uni.wav" --format praat | head -2 | grep -q 'Object class = "Formant 2"' && ok || bad "formants --format praat"
check_bad_sound() {  # name; file prepared by the caller
  rm -f "$T/out.csv"
  "$G" formants "$T/$1" -o "$T/out.csv" 2>"$T/err"; local rc=$?
  if input_error $rc "$T/$1" 0 && [ ! -e "$T/out.csv" ]; then ok
  else bad "formants $1: exit $rc, '$(cat "$T/err")'"; fi
}
: >"$T/empty.wav"; check_bad_sound empty.wav
printf 'this is not a sound file at all\n' >"$T/text.wav"; check_bad_sound text.wav
head -c 30 "$T/uni.wav" >"$T/cut_header.wav"; check_bad_sound cut_header.wav
check_bad_sound missing.wav
sox -n -r 16000 -c 1 -b 16 "$T/zero.wav" trim 0 0 2>/dev/null; check_bad_sound zero.wav
sox -D -n -r 16000 -c 1 -b 16 "$T/silence.wav" trim 0 0.5 2>/dev/null  # -D: no dither, true zeros
"$G" formants "$T/silence.wav" -o "$T/sil.csv" 2>"$T/err" && awk -F, 'NR>1 && $3 != "" { exit 1 }' "$T/sil.csv" && ok || bad "silence: a valid empty track"
# Stereo FLAC at another rate: channel 1 is analysed (the second channel here is silence).
sox "$T/uni.wav" -r 22050 "$T/stereo.flac" remix 1 1v0 2>/dev/null
"$G" formants "$T/stereo.flac" -o "$T/st.csv" && awk -F, 'NR==20 { exit !($3 > 400 && $3 < 600) }' "$T/st.csv" && ok || bad "stereo FLAC: channel 1 tracked"
# A WAV truncated in its data: whatever libsndfile recovers is tracked, or a clean error; never a crash.
head -c 20000 "$T/uni.wav" >"$T/cut_data.wav"
"$G" formants "$T/cut_data.wav" -o "$T/cut.csv" 2>"$T/err"; rc=$?
{ [ $rc -eq 0 ] && [ -s "$T/cut.csv" ]; } || { [ $rc -eq 2 ] && [ ! -e "$T/cut.csv" ]; } && ok || bad "truncated data: exit $rc"
"$G" formants "$T/uni.wav" --ceiling 10 >/dev/null 2>&1; [ $? -eq 2 ] && ok || bad "formants: out-of-range option exits 2"

# model: summary and drawing.
"$G" model --svg "$T/model.svg" >"$T/model.txt" && grep -q "^nodes 120, elements 102" "$T/model.txt" && grep -q "<svg xmlns" "$T/model.svg" && ok || bad "glossa model --svg"
printf '{"format": "glossa-tongue-2d",\n "nodes": [x]}\n' >"$T/bad_model.json"
"$G" model --model "$T/bad_model.json" --svg "$T/bad.svg" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -qE "^$T/bad_model.json:2: " "$T/err" && [ ! -e "$T/bad.svg" ] && ok || bad "bad model: exit $rc '$(cat "$T/err")'"

# simulate: the MOTION contract, contours, and bad command files.
printf 'time_s,GGP\n0,0\n0.05,-10\n0.1,-10\n' >"$T/cmd.csv"
"$G" simulate "$T/cmd.csv" -o "$T/motion.csv" --contours "$T/contours.csv" 2>/dev/null
[ "$(head -1 "$T/motion.csv")" = "time_s,TT_x_mm,TT_y_mm,TB_x_mm,TB_y_mm,TD_x_mm,TD_y_mm,TR_x_mm,TR_y_mm,area_cm2,penetration_mm,contact_force_n" ] && [ "$(wc -l <"$T/motion.csv")" -eq 22 ] && ok || bad "simulate MOTION format"
[ "$(head -1 "$T/contours.csv")" = "time_s,point,x_mm,y_mm" ] && ok || bad "simulate CONTOURS header"
check_bad_cmd() {  # name line content
  local name=$1 line=$2; shift 2
  printf "%b" "$*" >"$T/$name.csv"; rm -f "$T/m.csv" "$T/c.csv"
  "$G" simulate "$T/$name.csv" -o "$T/m.csv" --contours "$T/c.csv" 2>"$T/err"; local rc=$?
  if input_error $rc "$T/$name.csv" "$line" && [ ! -e "$T/m.csv" ] && [ ! -e "$T/c.csv" ]; then ok
  else bad "simulate $name: exit $rc '$(cat "$T/err")'"; fi
}
check_bad_cmd unknown_muscle 1 "time_s,GGP,XYZ\n0,0,0\n0.1,-5,0\n"
check_bad_cmd time_back 4 "time_s,GGP\n0,0\n0.1,-5\n0.05,-5\n"
check_bad_cmd non_numeric 3 "time_s,GGP\n0,0\n0.1,abc\n"
check_bad_cmd no_time 1 "GGP,time_s\n0,0\n"
check_bad_cmd empty 0 ""
# A command no tongue can follow: GGP and STY at −100 mm in 10 ms on a tongue 100 times softer
# than the shipped one whose muscles pull 10⁴ times harder (the shipped muscles saturate at their
# maximal forces, which the tongue survives; here an element inverts within 5 ms): exit 3, the
# time named, no output.
sed 's/"c10_pa": [0-9.]*/"c10_pa": 10/; s/"c20_pa": [0-9.]*/"c20_pa": 5/; s/"max_force_n": \([0-9.]*\)/"max_force_n": \1e4/' \
  "$(dirname "$0")/../../biomech/data/tongue2d.json" >"$T/soft.json"
printf 'time_s,GGP,STY\n0,0,0\n0.01,-100,-100\n0.2,-100,-100\n' >"$T/extreme.csv"; rm -f "$T/m.csv"
"$G" simulate "$T/extreme.csv" --model "$T/soft.json" -o "$T/m.csv" 2>"$T/err"; rc=$?
[ $rc -eq 3 ] && grep -qE "failed at t = [0-9.]+ s: .*(element|node) [0-9]+.*x = [-0-9.]+ mm, y = [-0-9.]+ mm" "$T/err" && [ ! -e "$T/m.csv" ] && ok || bad "failing simulation: exit $rc '$(cat "$T/err")'"

# render: the main job on a shipped score; every output's contract; bit-identical reruns.
K=$(dirname "$0")/../../scores/examples/kak.score
# GLOSSA_CLI_QUICK=1 (the sanitizer pass) skips the contracts that render: the pipeline itself
# is sanitized by test_synth there.
if [ "${GLOSSA_CLI_QUICK:-0}" != 1 ]; then
"$G" render "$K" -o "$T/kak.wav" --formants "$T/kak_f.csv" --areas "$T/kak_a.csv" --motion "$T/kak_m.csv" \
     --textgrid "$T/kak.TextGrid" 2>"$T/err" && ok || bad "render kak: $(cat "$T/err")"
awk -v d="$(soxi -D "$T/kak.wav")" 'BEGIN { exit !(d > 0.64 && d < 0.66) }' && ok || bad "render: the WAV lasts the score (0.65 s)"
"$G" formants "$T/kak.wav" -o "$T/kak_lpc.csv" && [ "$(head -1 "$T/kak_f.csv")" = "$(head -1 "$T/kak_lpc.csv")" ] && ok || bad "render --formants has the columns of glossa formants"
[ "$(head -1 "$T/kak_m.csv")" = "$(head -1 "$T/motion.csv")" ] && ok || bad "render --motion is the MOTION format of simulate"
"$G" tube "$T/kak_a.csv" -o "$T/kak_tube.wav" 2>"$T/err" && ok || bad "glossa tube reads render --areas: $(cat "$T/err")"
grep -q 'name = "phones"' "$T/kak.TextGrid" && [ "$(grep -c 'intervals \[' "$T/kak.TextGrid")" -eq 5 ] && ok || bad "render --textgrid: a phones tier of 5 intervals"
printf 'tg = Read from file: "%s"\nn = Get number of intervals: 1\nt = Get end time\nwriteInfoLine: n, " ", t\n' "$T/kak.TextGrid" >"$T/tg.praat"
[ "$(praat --run "$T/tg.praat" 2>/dev/null)" = "5 0.65" ] && ok || bad "Praat opens the TextGrid: '$(praat --run "$T/tg.praat" 2>&1)'"
"$G" render "$K" -o "$T/kak2.wav" --formants "$T/kak2_f.csv" --areas "$T/kak2_a.csv" --motion "$T/kak2_m.csv" --textgrid "$T/kak2.TextGrid"
cmp -s "$T/kak.wav" "$T/kak2.wav" && cmp -s "$T/kak_f.csv" "$T/kak2_f.csv" && cmp -s "$T/kak_a.csv" "$T/kak2_a.csv" \
  && cmp -s "$T/kak_m.csv" "$T/kak2_m.csv" && cmp -s "$T/kak.TextGrid" "$T/kak2.TextGrid" && ok || bad "render: reruns are byte-identical"
"$G" render "$K" -o "$T/fast.wav" --rate 2 --textgrid "$T/fast.TextGrid" && grep -q "^xmax = 0.325$" "$T/fast.TextGrid" && ok || bad "render --rate 2 halves the timing"
# --transitions: at rate 2 the last λ ramp (to the final silence's rest) takes the table's
# transition_ms / 2 (scaled, the default) or transition_ms (fixed); at rate 1 the policies agree.
tr_s=$(awk '/^transition_ms *=/ { print $3 / 1000 }' "$(dirname "$0")/../../scores/data/targets.toml")
last_ramp() { tail -2 "$1" | awk -F, 'NR == 1 { t = $1 } NR == 2 { printf "%.6f", $1 - t }'; }
for p in scaled fixed; do
  for r in 1 2; do "$G" render "$K" -o "$T/tr.wav" --rate $r --transitions $p --commands "$T/tr_${p}_$r.csv" || bad "render --transitions $p --rate $r"; done
done
[ "$(last_ramp "$T/tr_scaled_2.csv")" = "$(awk -v t="$tr_s" 'BEGIN { printf "%.6f", t / 2 }')" ] && ok || bad "--transitions scaled: the ramp at rate 2 is $(last_ramp "$T/tr_scaled_2.csv") s"
[ "$(last_ramp "$T/tr_fixed_2.csv")" = "$(awk -v t="$tr_s" 'BEGIN { printf "%.6f", t }')" ] && ok || bad "--transitions fixed: the ramp at rate 2 is $(last_ramp "$T/tr_fixed_2.csv") s"
cmp -s "$T/tr_scaled_1.csv" "$T/tr_fixed_1.csv" && ok || bad "--transitions: the policies differ at rate 1"
! cmp -s "$T/tr_scaled_2.csv" "$T/tr_fixed_2.csv" && ok || bad "--transitions: the policies agree at rate 2"
# … and check renders each case at its rate with the policy given.
printf '[[case]]\nname = "kak2"\nscore = "%s"\nrate = 2\n  [[case.expect]]\n  segment = "a"\n  F2_hz = [100, 3000]\n  source = "audio"\n' "$(readlink -f "$K")" >"$T/tr_suite.toml"
"$G" check "$T/tr_suite.toml" --transitions scaled >"$T/tr_check_s.txt" && "$G" check "$T/tr_suite.toml" --transitions fixed >"$T/tr_check_f.txt" \
  && ! cmp -s "$T/tr_check_s.txt" "$T/tr_check_f.txt" && ok || bad "check --transitions: the policies measure the same at rate 2"
"$G" render "$K" -o "$T/tr.wav" --transitions sometimes 2>"$T/err"; [ $? -eq 2 ] && grep -q "^--transitions: sometimes not in {scaled,fixed}" "$T/err" && ok || bad "--transitions sometimes: $(cat "$T/err")"
# Progress lines when stderr is not a terminal, only every --progress seconds (none by default
# for a short render); --max-duration counts the rendered duration (after --rate), before any work.
"$G" render "$K" -o "$T/p.wav" --progress 0.01 2>"$T/err" && grep -qE "^render: [a-z]+ +[0-9]+ % after [0-9]+ s$" "$T/err" && ok || bad "render --progress: '$(head -3 "$T/err")'"
"$G" render "$K" -o "$T/p.wav" 2>"$T/err" && [ ! -s "$T/err" ] && ok || bad "a short render prints no progress: '$(head -3 "$T/err")'"
rm -f "$T/p.wav"; "$G" render "$K" -o "$T/p.wav" --max-duration 0.5 2>"$T/err"; rc=$?
input_error $rc "$K" 7 && [ ! -e "$T/p.wav" ] && ok || bad "render --max-duration 0.5 of 0.65 s: exit $rc '$(cat "$T/err")'"
"$G" render "$K" -o "$T/p.wav" --max-duration 0.5 --rate 2 2>"$T/err" && ok || bad "render --max-duration 0.5 --rate 2 (0.325 s): '$(cat "$T/err")'"
if command -v praat >/dev/null; then  # Praat's short text format reads as the long one
  printf 'tg = Read from file: "%s"\nSave as short text file: "%s"\n' "$T/kak.TextGrid" "$T/short.TextGrid" >"$T/short.praat"
  praat --run "$T/short.praat" && "$G" render "$T/short.TextGrid" -o "$T/from_short.wav" && cmp -s "$T/kak.wav" "$T/from_short.wav" && ok || bad "render reads Praat's short TextGrid"
fi
# A TextGrid score renders like the text score it came from.
"$G" render "$T/kak.TextGrid" -o "$T/from_tg.wav" && cmp -s "$T/kak.wav" "$T/from_tg.wav" && ok || bad "render reads its own TextGrid"
fi
# Bad scores and target tables: FILE:LINE, exit 2, no output at all.
check_bad_score() {  # name line content [extra options]; the error names the score, or bad.toml with --targets
  local name=$1 line=$2 content=$3; shift 3
  printf "%b" "$content" >"$T/$name.score"; rm -f "$T"/o.*
  "$G" render "$T/$name.score" -o "$T/o.wav" --formants "$T/o.f" --areas "$T/o.a" --motion "$T/o.m" --textgrid "$T/o.tg" "$@" 2>"$T/err"; local rc=$?
  local file="$T/$name.score"; [ "$name" = bad_table ] && file="$T/bad.toml"
  if input_error $rc "$file" "$line" && ! ls "$T"/o.* >/dev/null 2>&1; then ok
  else bad "render $name: exit $rc '$(cat "$T/err")'"; fi
}
check_bad_score overlap 3 "0 0.1 _\n0.1 0.3 a\n0.25 0.4 k\n"
check_bad_score gap 3 "0 0.1 _\n0.1 0.3 a\n0.35 0.4 k\n"
check_bad_score unknown_phoneme 2 "0 0.1 _\n0.1 0.3 x\n"
check_bad_score negative_time 1 "-0.1 0.1 _\n0.1 0.3 a\n"
check_bad_score empty 0 ""
check_bad_score binary 1 "\x00\x01\x02\x89PNG"
check_bad_score bad_number 2 "0 0.1 _\n0.1 abc a\n"
check_bad_score no_interval_tier 0 'File type = "ooTextFile"\nObject class = "TextGrid"\nxmin = 0\nxmax = 1\ntiers? <exists>\nsize = 1\nitem []:\n    item [1]:\n        class = "TextTier"\n        name = "x"\n        xmin = 0\n        xmax = 1\n        points: size = 0\n'
printf '[phoneme._]\n[phoneme.a]\nlambda_mm = { HG = "x" }\n' >"$T/bad.toml"
check_bad_score bad_table 3 "0 0.1 _\n0.1 0.3 a\n" --targets "$T/bad.toml"
printf '[phoneme._]\n' >"$T/bad.toml"
check_bad_score no_target 2 "0 0.1 _\n0.1 0.3 a\n" --targets "$T/bad.toml"

# render --forces: each muscle's force and the contact, N, one row per frame.
if [ "${GLOSSA_CLI_QUICK:-0}" != 1 ]; then
"$G" render "$K" -o "$T/f.wav" --forces "$T/forces.csv" 2>"$T/err"; rc=$?
[ $rc -eq 0 ] && head -1 "$T/forces.csv" | grep -q "^time_s,GGP_n,GGM_n,GGA_n,STY_n,GH_n,MH_n,HG_n,VERT_n,IL_n,SL_n,contact_n$" \
  && [ "$(wc -l <"$T/forces.csv")" -eq 132 ] && ok || bad "render --forces: exit $rc '$(head -2 "$T/forces.csv")'"
fi

# check: a true suite passes (exit 0), a false expectation fails naming its case (exit 1),
# JUnit XML on request, a bad suite is FILE:LINE with exit 2 and no output.
cp "$K" "$T/kak.score"
if [ "${GLOSSA_CLI_QUICK:-0}" != 1 ]; then
printf '[[case]]\nname = "kak ok"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "a"\n  F1_hz = [500, 900]\n  source = "area"\n  [[case.expect]]\n  segment = "a"\n  closure = false\n' >"$T/true.toml"
"$G" check "$T/true.toml" --junit "$T/j.xml" >"$T/out" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q "^2 passed, 0 failed$" "$T/out" && grep -q "^PASS kak ok: a F1_hz (area) = [0-9]*, expected \[500, 900\]$" "$T/out" \
  && grep -q '<testsuite name=.* tests="2" failures="0"' "$T/j.xml" && ok || bad "check: a true suite: exit $rc '$(cat "$T/out")'"
printf '[[case]]\nname = "kak wrong"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "a"\n  F1_hz = [200, 300]\n  [[case.expect]]\n  segment = "a"\n  closure = true\n' >"$T/false.toml"
"$G" check "$T/false.toml" --junit "$T/jf.xml" >"$T/out" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "^FAIL kak wrong: a F1_hz (audio)" "$T/out" && grep -q "^FAIL kak wrong: a closure = false, expected true$" "$T/out" \
  && grep -q "^0 passed, 2 failed$" "$T/out" && grep -q '<failure message="measured' "$T/jf.xml" && ok || bad "check: a false suite: exit $rc '$(cat "$T/out")'"
fi
check_bad_suite() {  # name line content
  local name=$1 line=$2; printf "%b" "$3" >"$T/$name.toml"; rm -f "$T/jb.xml"
  "$G" check "$T/$name.toml" --junit "$T/jb.xml" >"$T/out" 2>"$T/err"; local rc=$?
  if input_error $rc "$T/$name.toml" "$line" && [ ! -e "$T/jb.xml" ] && [ ! -s "$T/out" ]; then ok
  else bad "check $name: exit $rc '$(cat "$T/err")'"; fi
}
check_bad_suite syntax 2 '[[case]]\nname = \n'
check_bad_suite unknown_key 4 '[[case]]\nname = "x"\nscore = "kak.score"\ncolour = 1\n'
check_bad_suite missing_score 3 '[[case]]\nname = "x"\nscore = "nowhere.score"\n  [[case.expect]]\n  segment = "a"\n  closure = true\n'
check_bad_suite bad_range 6 '[[case]]\nname = "x"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "a"\n  F1_hz = [900, 500]\n'
check_bad_suite bad_source 7 '[[case]]\nname = "x"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "a"\n  F1_hz = [500, 900]\n  source = "ear"\n'
check_bad_suite unknown_phoneme 5 '[[case]]\nname = "x"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "q"\n  closure = true\n'
check_bad_suite no_expectation 1 '[[case]]\nname = "x"\nscore = "kak.score"\n'
check_bad_suite empty 0 ''
printf '0 0.1 _\n0.1 0.2 x\n' >"$T/bad_in_suite.score"
printf '[[case]]\nname = "good"\nscore = "kak.score"\n  [[case.expect]]\n  segment = "k"\n  closure = true\n[[case]]\nname = "bad"\nscore = "bad_in_suite.score"\n  [[case.expect]]\n  segment = "a"\n  closure = true\n' >"$T/badscore.toml"
"$G" check "$T/badscore.toml" >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -qE "^$T/bad_in_suite.score:2: " "$T/err" && [ ! -s "$T/out" ] && ok || bad "check: a bad score in the suite is found before any rendering: exit $rc '$(cat "$T/err")'"

# fit: a (short) fit writes a [phoneme.V] entry that the target table reader and render accept,
# and a report with the contract's quantities; a non-vowel is exit 2.
if [ "${GLOSSA_CLI_QUICK:-0}" != 1 ]; then
"$G" fit a --F1 600 --F2 1200 --F3 2600 --muscles HG --no-lips --max-evaluations 3 -o "$T/fit_a.toml" --report "$T/fit_a.csv" 2>"$T/err" \
  && grep -q '^\[phoneme.a\]$' "$T/fit_a.toml" && grep -q '^source = "glossa fit a --F1 600 --F2 1200 --F3 2600' "$T/fit_a.toml" \
  && grep -q '^achieved_F1_hz,' "$T/fit_a.csv" && grep -q '^evaluations,3$' "$T/fit_a.csv" && ok || bad "fit: output '$(cat "$T/err")'"
{ printf '[phoneme._]\nglottis = "silent"\n'; cat "$T/fit_a.toml"; } >"$T/fitted.toml"
printf '0 0.1 _\n0.1 0.3 a\n0.3 0.4 _\n' >"$T/a.score"
"$G" render "$T/a.score" --targets "$T/fitted.toml" -o "$T/fitted.wav" 2>"$T/err" && ok || bad "render with a fitted entry: $(cat "$T/err")"
# The entry's source is the command that made it, runnable as written (its integrator and
# contact settings included; curve contact is the default, so nodes is recorded).
"$G" fit a --F1 600 --F2 1200 --F3 2600 --muscles HG --no-lips --max-evaluations 2 --tolerance 0.01 --contact nodes \
  -o "$T/fit_t.toml" 2>"$T/err"
src=$(sed -n 's/^source = "glossa \(.*\) → .*/\1/p' "$T/fit_t.toml")
grep -q -- "--tolerance 0.01" <<<"$src" && grep -q -- "--contact nodes" <<<"$src" \
  && "$G" $src -o "$T/fit_t2.toml" 2>"$T/err" && cmp -s "$T/fit_t.toml" "$T/fit_t2.toml" \
  && ok || bad "fit: the recorded command '$src' runs again to the same entry: $(cat "$T/err")"
"$G" render "$T/a.score" --targets "$T/fitted.toml" --contact curve -o "$T/curve.wav" 2>"$T/err" && [ -s "$T/curve.wav" ] \
  && ok || bad "render --contact curve: $(cat "$T/err")"
"$G" render "$T/a.score" --contact sides -o "$T/sides.wav" 2>"$T/err"; rc=$?
[ $rc -ne 0 ] && [ ! -e "$T/sides.wav" ] && ok || bad "render --contact of an unknown kind: exit $rc"
fi
"$G" fit k --F1 600 --F2 1200 --F3 2600 >/dev/null 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && ok || bad "fit of a stop: exit $rc '$(cat "$T/err")'"
"$G" fit a --F1 600 --F2 1200 --F3 2600 --start zz -o "$T/fit_zz.toml" 2>"$T/err"; rc=$?
input_error $rc --start 0 && grep -q "unknown phoneme 'zz'" "$T/err" && [ ! -e "$T/fit_zz.toml" ] \
  && ok || bad "fit --start of an unknown phoneme: exit $rc '$(cat "$T/err")'"

# analyze: one minimum-jerk dorsum stroke (10 mm forward in 200 ms from 0.2 s) in a 1-s motion
# file; the row's measures are the closed form's (amplitude 9.89 mm between the 10 % crossings,
# c index 1.57), its segment the interval holding its end (0.383 s).
"$G" analyze --help >"$T/help" 2>&1 && grep -q -i "usage" "$T/help" && ok || bad "glossa analyze --help"
awk 'BEGIN { print "time_s,TT_x_mm,TT_y_mm,TD_x_mm,TD_y_mm,area_cm2"
  for (i = 0; i <= 200; i++) { t = i * 0.005; u = (t - 0.2) / 0.2; if (u < 0) u = 0; if (u > 1) u = 1
    printf "%.4f,5,1,%.4f,20,3.1\n", t, 30 + 10 * u^3 * (10 - 15 * u + 6 * u^2) } }' >"$T/mj.csv"
tg_interval() { printf '        intervals [%s]:\n            xmin = %s\n            xmax = %s\n            text = "%s"\n' "$@"; }
{ printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\nxmin = 0\nxmax = 1\ntiers? <exists>\nsize = 1\nitem []:\n'
  printf '    item [1]:\n        class = "IntervalTier"\n        name = "phones"\n        xmin = 0\n        xmax = 1\n        intervals: size = 3\n'
  tg_interval 1 0 0.3 a; tg_interval 2 0.3 0.5 k; tg_interval 3 0.5 1 ""; } >"$T/mj.TextGrid"
"$G" analyze "$T/mj.csv" --textgrid "$T/mj.TextGrid" >"$T/kin.csv" 2>"$T/err" \
  && [ "$(head -1 "$T/kin.csv")" = "landmark,start_s,end_s,segment,amplitude_mm,duration_s,peak_speed_cm_s,peak_time_rel,speed_peaks,c_index" ] \
  && [ "$(wc -l <"$T/kin.csv")" -eq 2 ] \
  && awk -F, 'NR == 2 { exit !($1 == "TD" && $4 == "k" && $5 > 9.8 && $5 < 9.98 && $9 == 1 && $10 > 1.54 && $10 < 1.60) }' "$T/kin.csv" \
  && ok || bad "analyze of a minimum-jerk stroke: '$(cat "$T/kin.csv" "$T/err")'"
"$G" analyze "$T/mj.csv" -o "$T/kin_o.csv" >"$T/out" 2>"$T/err" && [ ! -s "$T/out" ] \
  && awk -F, 'NR == 2 { exit !($4 == "") }' "$T/kin_o.csv" && ok || bad "analyze -o, no segment without --textgrid"
check_bad_analyze() {  # name blamed-file line content options…: $T/name.csv holds the content
  local name=$1 file=$2 line=$3; printf "%b" "$4" >"$T/$name.csv"; shift 4
  rm -f "$T/kin_bad.csv"
  "$G" analyze "$@" -o "$T/kin_bad.csv" 2>"$T/err"; local rc=$?
  input_error $rc "$file" "$line" && [ ! -e "$T/kin_bad.csv" ] && ! ls "$T" | grep -q "kin_bad.csv." && ok \
    || bad "analyze $name: exit $rc '$(cat "$T/err")'"
}
motion_bad() {  # name line content [options]: a bad motion file
  check_bad_analyze "$1" "$T/$1.csv" "$2" "$3" "$T/$1.csv" "${@:4}"
}
good_rows="0,1,2\n0.005,1,2\n0.010,1,2\n0.015,1,2\n0.020,1,2\n"
check_bad_analyze missing_file "$T/nowhere.csv" 0 "" "$T/nowhere.csv"
motion_bad wrong_header 1 "t,TD_x_mm,TD_y_mm\n$good_rows"
motion_bad no_landmark 1 "time_s,area_cm2,penetration_mm\n$good_rows"
motion_bad lone_x 1 "time_s,TD_x_mm,TD_z_mm\n$good_rows"
motion_bad non_numeric 4 "time_s,TD_x_mm,TD_y_mm\n0,1,2\n0.005,1,2\n0.010,one,2\n0.015,1,2\n0.020,1,2\n"
motion_bad nan 3 "time_s,TD_x_mm,TD_y_mm\n0,1,2\n0.005,nan,2\n0.010,1,2\n0.015,1,2\n0.020,1,2\n"
motion_bad time_repeats 4 "time_s,TD_x_mm,TD_y_mm\n0,1,2\n0.005,1,2\n0.005,1,2\n0.015,1,2\n0.020,1,2\n"
motion_bad non_uniform 5 "time_s,TD_x_mm,TD_y_mm\n0,1,2\n0.005,1,2\n0.010,1,2\n0.020,1,2\n0.025,1,2\n0.030,1,2\n"
motion_bad too_few 4 "time_s,TD_x_mm,TD_y_mm\n0,1,2\n0.005,1,2\n0.010,1,2\n"
motion_bad lowpass_above_nyquist 0 "time_s,TD_x_mm,TD_y_mm\n$good_rows" --lowpass 150
check_bad_analyze not_a_textgrid "$T/not_a_textgrid.csv" 1 "0 0.1 a\n" "$T/mj.csv" --textgrid "$T/not_a_textgrid.csv"
check_bad_analyze unknown_tier "$T/mj.TextGrid" 0 "" "$T/mj.csv" --textgrid "$T/mj.TextGrid" --tier words

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
