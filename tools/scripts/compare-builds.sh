#!/usr/bin/env bash
# compare-builds.sh GLOSSA_A GLOSSA_B [OUT]: runs both programs on the same fixed requests — every
# job, every output file of render on each shipped score, the shipped area functions (nasal
# ones included), fits, plots, a batch, and bad requests for their messages — and lists the
# files whose bytes differ (exit 1 if any). Run it to check that a refactoring changes no output:
#   bash tools/scripts/compare-builds.sh OLD/tools/glossa build/tools/glossa
# --help texts are compared too but listed apart (wording may change with the options). Outputs
# and stdout/stderr of each run are kept in OUT (default: a temporary folder, then removed).
set -u
ROOT=$(cd "$(dirname "$0")" && while [ ! -d tools ]; do cd ..; done && pwd)
A=$(readlink -f "${1:?usage: compare-builds.sh GLOSSA_A GLOSSA_B [OUT]}")
B=$(readlink -f "${2:?usage: compare-builds.sh GLOSSA_A GLOSSA_B [OUT]}")
OUT=${3:-$(mktemp -d)}; [ $# -ge 3 ] || trap 'rm -rf "$OUT"' EXIT

record() {  # GLOSSA FOLDER
  local G=$1 O=$2 R=$ROOT/scores/examples E=$ROOT/acoustics/examples
  rm -rf "$O"; mkdir -p "$O"; cd "$O" || exit 2
  run() { local name=$1; shift; "$G" "$@" >"$name.stdout" 2>"$name.stderr"; echo $? >"$name.rc"; }
  for s in "$R"/*.score; do
    local b; b=$(basename "$s" .score)
    run render_$b render "$s" -o $b.wav --formants $b.f.csv --areas $b.a.csv --motion $b.m.csv --contours $b.c.csv \
      --forces $b.n.csv --commands $b.cmd.csv --textgrid $b.TextGrid --svg $b.svg --html $b.html
  done
  run render_fast render "$R/kak.score" -o kak_fast.wav --rate 2 --float --seed 3 --fs 16000 --frame 0.004 --textgrid kak_fast.TextGrid
  run render_nodes render "$R/kak.score" -o kak_nodes.wav --contact nodes --tolerance 0.01 --full-scale-pa 2
  for sub in "" transfer tube formants model simulate render check fit analyze plot batch; do
    "$G" $sub --help >"help_${sub:-main}.txt" 2>&1
  done
  for a in "$E"/*.csv; do
    local n; n=$(basename "$a" .csv)
    run transfer_$n transfer "$a" --spectrum $n.spec.csv --fmax 5000 --df 10 --zeros $n.zeros.csv
    run transferL_$n transfer "$a" --lossless
    run tube_$n tube "$a" -o tube_$n.wav --duration 0.2 --f0 120 --seed 5
  done
  run transfer_port transfer "$E/two_tube_a.csv" --nasal-port 0.5 --nasal-port-at 7.7 --zeros port.zeros.csv
  run tube_port tube "$E/two_tube_a.csv" -o tube_port.wav --nasal-port 0.5 --nasal-port-at 7.7 --duration 0.2
  run tube_closed tube "$E/nasal_m.csv" -o tube_closed.wav --nasal-port 0 --duration 0.2
  run tube_opts tube "$E/glide_a_i.csv" -o tube_glide.wav --float --rd 1.2
  run tube_imp tube "$E/two_tube_i.csv" -o tube_imp.wav --impulse --lossless --duration 0.1
  run tube_cal tube "$E/two_tube_i.csv" -o tube_cal.wav --full-scale-pa 0.01 --duration 0.1 --peak-dbfs -6 --fs 22050
  run formants_kak formants kak.wav -o formants_kak.csv
  run formants_kakp formants kak.wav --format praat --ceiling 5500 --step 0.01 --window 0.03 --formants 4.5
  run simulate simulate "$ROOT/biomech/examples/ggp_sty_hg.csv" -o sim.m.csv --contours sim.c.csv --frame 0.01
  run simulate_stdout simulate "$ROOT/biomech/examples/ggp_sty_hg.csv" --contact nodes --tolerance 0.01
  run model model --svg model.svg --model "$ROOT/biomech/data/tongue2d.json"  # (the summary names its file)
  run model_modes model --modes --posture k -o modes_k.csv
  run analyze analyze kak.m.csv --textgrid kak.TextGrid -o kin.csv
  run analyze_stdout analyze kik.m.csv --lowpass 10 --min-speed 2
  run check check "$ROOT/tests/regression/suite.toml" --junit check.xml
  sed -i 's/time="[0-9.e+-]*"/time=""/g' check.xml
  run fit_a fit a --F1 700 --F2 1250 --F3 2600 --max-evaluations 6 --report fit_a.csv -o fit_a.toml
  run fit_a2 fit a --F1 650 --F2 1300 --F3 2500 --max-evaluations 4 --muscles HG,SL --no-lips --start @ \
    --effort 0.01 --tolerance 0.01 --contact nodes
  run fit_a3 fit a --F1 650 --F2 1300 --F3 2500 --max-evaluations 3 --start-lambda HG=-10,SL=-2 --start-lips 20,40,8
  run fit_k fit k --closure --max-evaluations 4 --report fit_k.csv -o fit_k.toml
  run fit_plan fit k --closure --contexts a,i --max-evaluations 2 --start-timing 60,10 --report fit_plan.csv -o fit_plan.toml
  run plot_wav plot --wav kak.wav --formants kak.f.csv --textgrid kak.TextGrid -o plot_wav.svg
  run plot_areas plot --areas kak.a.csv -o plot_areas.svg --title areas
  run plot_motion plot --motion kak.m.csv -o plot_motion.svg
  run plot_compare plot --compare kak.c.csv kik.c.csv --textgrid kak.TextGrid kik.TextGrid --labels A B -o plot_cmp.svg
  printf '{"render": "%s", "rate": 1.5, "o": "batch/kak15.wav", "textgrid": "batch/kak15.TextGrid"}\n' "$R/kak.score" >jobs.jsonl
  run batch batch jobs.jsonl --jobs 1
  # Bad requests: their messages.
  run bad_rate render "$R/kak.score" --rate 20 -o bad.wav
  run bad_contact render "$R/kak.score" --contact sides -o bad.wav
  run bad_fs tube "$E/two_tube_a.csv" -o bad.wav --fs 1000
  run bad_port tube "$E/two_tube_a.csv" -o bad.wav --nasal-port 0.5
  run bad_port_range transfer "$E/two_tube_a.csv" --nasal-port 20
  run bad_port_at transfer "$E/nasal_m.csv" --nasal-port-at 40
  run bad_fit fit k --F1 600 --F2 1200 --F3 2600
  run bad_start fit a --F1 600 --F2 1200 --F3 2600 --start zz
  run bad_start_lambda fit a --F1 600 --F2 1200 --F3 2600 --start-lambda HG
  run bad_start_lips fit a --F1 600 --F2 1200 --F3 2600 --start-lips 1,2
  run bad_contexts fit k --closure --contexts a,zz
  run bad_fitvowel fit a --F1 600
  run bad_closure fit a --closure
  run bad_maxdur render "$R/kak.score" --max-duration 0.5 -o bad.wav
  run bad_lowpass analyze kak.m.csv --lowpass 150
  printf '{"render": "kak.score", "rate": 20}\n' >bad_jobs.jsonl
  run bad_batch batch bad_jobs.jsonl
  # What names the program, the folders or a clock is not the output.
  sed -i "s#$G#GLOSSA#g; s#$O#OUT#g; s#$ROOT#ROOT#g; s/([0-9.]* s)//g" ./*.stderr ./*.stdout help_*.txt
}

record "$A" "$OUT/a" >/dev/null 2>&1
record "$B" "$OUT/b" >/dev/null 2>&1
cd "$OUT" || exit 2
differ=0
for f in $( (cd a && find . -type f; cd ../b && find . -type f) | sort -u); do
  cmp -s "a/$f" "b/$f" && continue
  case $f in ./help_*) echo "help differs: ${f#./}" ;; *) echo "DIFFERS: ${f#./}"; differ=1 ;; esac
done
echo "$(cd a && find . -type f | wc -l) files compared"
exit $differ
