#!/usr/bin/env bash
# Installs what is missing, checks the C++ formatting (tools/scripts/format.sh --check), builds glossa
# with its tests and the Python module (made importable: tools/scripts/install-python.sh) and runs them
# all (ctest), then
#   - one clang++ build with -Werror, instrumented with AddressSanitizer + UndefinedBehaviorSanitizer
#     and libFuzzer's coverage: the unit tests run in it, and the fuzz targets link libFuzzer;
#   - every reader's fuzz target replayed deterministically (tools/scripts/fuzz.sh --ci: the kept inputs,
#     then a fixed number of mutations from a fixed seed), so a commit always gets the same verdict.
# GLOSSA_SKIP_SANITIZERS=1 / GLOSSA_SKIP_FUZZ=1 leave a pass out. Each pass prints its time.
set -euo pipefail
cd "$(dirname "$0")/.."
lap() { echo "test.sh: $1 done at $(( SECONDS / 60 )) min $(( SECONDS % 60 )) s"; }
bash tools/scripts/install-deps.sh
lap "install-deps"
# Every C++ file as clang-format writes it (.clang-format; tools/scripts/format.sh rewrites them).
bash tools/scripts/format.sh --check
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGLOSSA_WERROR=ON >/dev/null
cmake --build build -j"$jobs"
# The Python module importable by /usr/bin/python3 from anywhere (a .pth naming build/).
bash tools/scripts/install-python.sh build
lap "g++ build"
(cd build && ctest --output-on-failure -j"$jobs")
lap "g++ tests"
# The long simulations (muscles, the integrator against a tight run, the modes at every posture,
# fits, the stops in running speech, Praat comparisons of renders, the regression suite) are
# compiler-independent physics already checked above; the sanitizer pass leaves them out — the
# code they run is run under the sanitizers by shorter tests (one /kVk/ example with its
# closures, the voiced stop, the renders' bit-identity, the Jacobians) — and the refit of
# shipped targets, which reproduces an entry with the g++ build that made it (another compiler's
# rounding ends a fit elsewhere).
long="PraatAgreement|TongueMuscles|TongueIntegrator|AgainstPraat|KnownVowels|VowelFit|KvkPraat|FrenchVowels|RateStudyPraat|regression_suite|MuscleForces|targets_are_reproducible"
long="$long|ClosureFit|VelarClosure|RunningStops|KvkExample.*(kik|kuk)|TongueSimulation.DefaultTolerance|TongueModes.SpeechBand"
# One clang++ build, warnings as errors, with AddressSanitizer, UndefinedBehaviorSanitizer and
# libFuzzer's coverage (GLOSSA_FUZZ): the clang++ build, the sanitizer tests and the fuzz targets
# in one (three builds' worth of checking for the price of one).
if [ "${GLOSSA_SKIP_SANITIZERS:-0}" != 1 ] || [ "${GLOSSA_SKIP_FUZZ:-0}" != 1 ]; then
  cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOSSA_FUZZ=ON \
        -DGLOSSA_WERROR=ON -DGLOSSA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  lap "clang++ build (ASan, UBSan, fuzzer coverage)"
fi
if [ "${GLOSSA_SKIP_SANITIZERS:-0}" != 1 ]; then
  # Under the sanitizers (≈ 10× slower) the CLI contracts that render are left out too, and the
  # batch and cluster tests (40 renders; their job reader is fuzzed under ASan below).
  (cd build-asan && GLOSSA_CLI_QUICK=1 ctest --output-on-failure -j"$jobs" -E "$long|^batch$|cluster_recipes")
  lap "tests under ASan and UBSan"
fi
# Every reader's fuzz target, replayed from its kept inputs and a fixed seed (tools/scripts/fuzz.sh --ci;
# open-ended exploration: tools/scripts/fuzz.sh SECONDS, docs/robustness.md).
if [ "${GLOSSA_SKIP_FUZZ:-0}" != 1 ]; then
  GLOSSA_FUZZ_BUILD=build-asan bash tools/scripts/fuzz.sh --ci
  lap "fuzz replay"
fi
echo "test.sh: all passes done in $(( SECONDS / 60 )) min $(( SECONDS % 60 )) s"
