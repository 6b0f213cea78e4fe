#!/usr/bin/env bash
# Fuzzes every reader of glossa with libFuzzer (clang), SECONDS each (default 600), two at a
# time, in build-fuzz/ (or GLOSSA_FUZZ_BUILD). Seeds: the shipped examples, the malformed-input corpus and the kept
# regression inputs (tests/fuzz/regressions/TARGET/, replayed first: each must pass).
# A finding (crash, sanitizer report, an exception other than InputError, a timeout, a huge
# allocation) is left in BUILD/artifacts/TARGET/ and makes the script exit 1; copy it to
# tests/fuzz/regressions/TARGET/ once fixed.
# Usage: tools/scripts/fuzz.sh [SECONDS]      tools/scripts/fuzz.sh --ci   (30 s each, at most ~4 minutes in all)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); cd "${here%/tools*}"  # the checkout: the folder holding tools/
parallel_runs=2
targets=(score areas csv targets model suite audio jobs formants)
if [ "${1:-}" = --ci ]; then
  seconds=$(( 240 * parallel_runs / ${#targets[@]} )); [ $seconds -gt 30 ] && seconds=30
else
  seconds=${1:-600}
fi
# The build: build-fuzz, or GLOSSA_FUZZ_BUILD, a folder already configured with GLOSSA_FUZZ=ON
# (tools/test.sh runs the sanitizer tests and the fuzzers from one such build).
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
seeds() {  # target → folders and files of seeds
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

fuzz_one() {  # target
  local t=$1 corpus=$B/corpus/$1 art=$B/artifacts/$1 reg=tests/fuzz/regressions/$1
  mkdir -p "$corpus" "$art"
  for s in $(seeds "$t"); do
    find "$s" -maxdepth 1 -type f -size -200k -exec cp {} "$corpus/" \; 2>/dev/null || true
  done
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    "$B/tests/fuzz/fuzz_$t" -rss_limit_mb=2048 -timeout=10 "$reg"/* >"$B/fuzz_$t.replay.log" 2>&1 \
      || { echo "fuzz $t: a regression input fails again (see $B/fuzz_$t.replay.log)"; return 1; }
  fi
  "$B/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=131072 \
    -artifact_prefix="$art/" -print_final_stats=1 "$corpus" >"$B/fuzz_$t.log" 2>&1
  local rc=$? runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$B/fuzz_$t.log" | grep -o '[0-9]*$' || echo "?")
  if [ $rc -eq 0 ] && [ -z "$(ls -A "$art")" ]; then
    echo "fuzz $t: ${seconds} s, $runs runs, no finding"
  else
    echo "fuzz $t: FINDING after $runs runs (exit $rc): $(ls "$art" | head -3 | tr '\n' ' ') — see $B/fuzz_$t.log"
    return 1
  fi
}
export -f fuzz_one seeds; export B M seconds
set +e
printf '%s\n' "${targets[@]}" | xargs -P $parallel_runs -I{} bash -c 'fuzz_one {}'
rc=$?
[ $rc -eq 0 ] && echo "fuzz: ${#targets[@]} targets, $seconds s each, no finding" || echo "fuzz: findings (exit $rc)"
exit $(( rc == 0 ? 0 : 1 ))
