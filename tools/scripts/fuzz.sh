#!/usr/bin/env bash
# Fuzzes every reader of glossa with libFuzzer (clang), two targets at a time, in build-fuzz/ (or
# GLOSSA_FUZZ_BUILD, a folder already configured with GLOSSA_FUZZ=ON).
#   tools/scripts/fuzz.sh [SECONDS]   explore: SECONDS per target (default 600) from a new random seed;
#                             the growing corpus stays in BUILD/corpus/TARGET.
#   tools/scripts/fuzz.sh --ci        replay, deterministically (what tools/test.sh runs): every kept input —
#                             the regressions (tests/fuzz/regressions/TARGET/), the kept corpus
#                             (tests/fuzz/corpus/TARGET/) and the seeds — then a fixed number of
#                             mutations from a fixed seed, in a fresh corpus folder: the same commit
#                             always runs the same inputs and gives the same verdict and counts.
#   tools/scripts/fuzz.sh --keep      after an exploration: merge BUILD/corpus/TARGET into the kept corpus
#                             (libFuzzer -merge=1: only inputs that add coverage), for CI to replay.
# A finding (crash, sanitizer report, an exception other than InputError, a timeout, a huge
# allocation) is left in BUILD/artifacts/TARGET/ and makes the script exit 1; once fixed, copy it
# to tests/fuzz/regressions/TARGET/ (and the malformed corpus, tests/malformed/, when a command
# reads it), so that every later run replays it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); cd "${here%/tools*}"  # the checkout: the folder holding tools/
parallel_runs=2
targets=(score areas csv targets model suite audio jobs formants)
mode=explore seconds=600
case "${1:-}" in
  --ci) mode=ci ;;
  --keep) mode=keep ;;
  '') ;;
  *) seconds=$1 ;;
esac
# Inputs per target in --ci (the kept ones included): 15–20 s each on a loaded 2-core machine under
# ASan (the audio target decodes through libsndfile, ≈ 10× slower per input than the text ones).
ci_runs() {
  case $1 in
    audio) echo 8000 ;;
    targets|suite|jobs|model) echo 50000 ;;
    score) echo 80000 ;;
    *) echo 100000 ;;
  esac
}
ci_seed=1
# libFuzzer's mutations use the operands of the target's comparisons, pointers among them, so
# with address-space randomisation two runs from one seed explore differently: --ci runs the
# targets with it off (setarch -R), where the same seed gives the same inputs, coverage and verdict.
norandom=(setarch "$(uname -m)" -R)
"${norandom[@]}" true 2>/dev/null || norandom=()

B=${GLOSSA_FUZZ_BUILD:-build-fuzz}
mkdir -p $B
configure() {
  grep -q '^GLOSSA_FUZZ:BOOL=ON' $B/CMakeCache.txt 2>/dev/null ||
    cmake -S . -B $B -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOSSA_FUZZ=ON \
      -DGLOSSA_BUILD_TESTS=OFF -DGLOSSA_BUILD_BENCHMARKS=OFF
}
{ configure && cmake --build $B -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}"); } >$B/fuzz-build.log 2>&1 \
  || { tail -20 $B/fuzz-build.log; echo "fuzz: the build failed ($B/fuzz-build.log)"; exit 1; }

M=tests/malformed
seeds() {  # target → folders of seeds
  case $1 in
    score)   echo scores/examples $M/score $M/textgrid tests/fuzz/seeds/score ;;
    areas)   echo acoustics/examples $M/areas ;;
    csv)     echo biomech/examples $M/commands $M/areas ;;
    targets) echo scores/data $M/targets ;;
    model)   echo biomech/data $M/model ;;
    suite)   echo tests/regression $M/suite ;;
    audio)   echo tests/fuzz/seeds/audio ;;
    jobs)    echo tools/examples $M/jobs ;;
    formants) echo tests/fuzz/seeds/formants ;;
  esac
}
fill() {  # target folder: the seeds and the kept inputs, copied into folder
  local s
  for s in $(seeds "$1") tests/fuzz/corpus/$1 tests/fuzz/regressions/$1; do
    [ -d "$s" ] && find "$s" -maxdepth 1 -type f -size -200k ! -name README.md -exec cp {} "$2/" \;
  done
  return 0
}

fuzz_one() {  # target
  local t=$1 art=$B/artifacts/$1 reg=tests/fuzz/regressions/$1 corpus runs cov
  local common=(-timeout=10 -rss_limit_mb=2048 -max_len=131072 -artifact_prefix="$art/" -print_final_stats=1)
  rm -rf "$art"; mkdir -p "$art"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    "$B/tests/fuzz/fuzz_$t" -rss_limit_mb=2048 -timeout=10 "$reg"/* >"$B/fuzz_$t.replay.log" 2>&1 \
      || { echo "fuzz $t: a regression input fails again (see $B/fuzz_$t.replay.log)"; return 1; }
  fi
  if [ "$mode" = ci ]; then
    corpus=$B/corpus-ci/$t; rm -rf "$corpus"; mkdir -p "$corpus"; fill "$t" "$corpus"
    # Without setarch (not permitted here), the comparison tracing is what differs between runs.
    local fixed=(); [ -n "$norandom_cmd" ] || fixed=(-use_cmp=0 -use_memmem=0)
    $norandom_cmd "$B/tests/fuzz/fuzz_$t" -seed=$ci_seed -runs="$(ci_runs "$t")" -reload=0 "${fixed[@]}" "${common[@]}" \
      "$corpus" >"$B/fuzz_$t.log" 2>&1
  else
    corpus=$B/corpus/$t; mkdir -p "$corpus"; fill "$t" "$corpus"
    "$B/tests/fuzz/fuzz_$t" -max_total_time="$seconds" "${common[@]}" "$corpus" >"$B/fuzz_$t.log" 2>&1
  fi
  local rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$B/fuzz_$t.log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -oE 'DONE +cov: [0-9]+ ft: [0-9]+ corp: [0-9]+' "$B/fuzz_$t.log" | sed 's/DONE *//' || echo "?")
  local what="${seconds} s"; [ "$mode" = ci ] && what="seed $ci_seed"
  if [ $rc -eq 0 ] && [ -z "$(ls -A "$art")" ]; then
    echo "fuzz $t: $what, $runs runs ($cov), no finding"
  else
    echo "fuzz $t: FINDING after $runs runs (exit $rc): $(ls "$art" | head -3 | tr '\n' ' ') — see $B/fuzz_$t.log"
    return 1
  fi
}

keep_one() {  # target: the exploration's corpus merged into the kept one
  local t=$1 kept=tests/fuzz/corpus/$1
  [ -d "$B/corpus/$t" ] || { echo "fuzz $t: no corpus in $B/corpus/$t (explore first)"; return 1; }
  mkdir -p "$kept"
  "$B/tests/fuzz/fuzz_$t" -merge=1 -rss_limit_mb=2048 -timeout=10 -max_len=131072 "$kept" "$B/corpus/$t" \
    >"$B/fuzz_$t.merge.log" 2>&1 || { echo "fuzz $t: merge failed ($B/fuzz_$t.merge.log)"; return 1; }
  echo "fuzz $t: kept corpus $(ls "$kept" | wc -l) inputs, $(du -sk "$kept" | cut -f1) kB"
}

norandom_cmd="${norandom[*]}"
export -f fuzz_one keep_one seeds fill ci_runs; export B M seconds mode ci_seed norandom_cmd
set +e
if [ "$mode" = keep ]; then
  printf '%s\n' "${targets[@]}" | xargs -I{} bash -c 'keep_one {}'
  exit $?
fi
printf '%s\n' "${targets[@]}" | xargs -P $parallel_runs -I{} bash -c 'fuzz_one {}'
rc=$?
summary="${#targets[@]} targets"; [ "$mode" = ci ] && summary="$summary replayed (seed $ci_seed)" || summary="$summary, $seconds s each"
[ $rc -eq 0 ] && echo "fuzz: $summary, no finding" || echo "fuzz: findings (exit $rc)"
exit $(( rc == 0 ? 0 : 1 ))
