#!/usr/bin/env bash
# Installs what is missing, checks the C++ formatting (tools/scripts/format.sh --check), builds glossa
# with its tests and the Python module (made importable: tools/scripts/install-python.sh) and runs them
# all (ctest), then
#   - the same Release build and tests with clang++ (both compilers build with -Werror);
#   - the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer (clang++), in the
#     same build as the libFuzzer targets;
#   - every reader under libFuzzer for 30 s each (tools/scripts/fuzz.sh --ci).
# GLOSSA_SKIP_CLANG=1 / GLOSSA_SKIP_SANITIZERS=1 / GLOSSA_SKIP_FUZZ=1 leave a pass out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/scripts/install-deps.sh
# Every C++ file as clang-format writes it (.clang-format; tools/scripts/format.sh rewrites them).
bash tools/scripts/format.sh --check
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGLOSSA_WERROR=ON >/dev/null
cmake --build build -j"$jobs"
# The Python module importable by /usr/bin/python3 from anywhere (a .pth naming build/).
bash tools/scripts/install-python.sh build
(cd build && ctest --output-on-failure -j"$jobs")
# The long simulations (muscles, the integrator against a tight run, fits, Praat comparisons of
# renders, the regression suite) are compiler-independent physics already checked above; the
# other passes leave them out.
long="PraatAgreement|TongueMuscles|TongueIntegrator|AgainstPraat|KnownVowels|VowelFit|KvkPraat|FrenchVowels|RateStudyPraat|regression_suite|MuscleForces"
if [ "${GLOSSA_SKIP_CLANG:-0}" != 1 ]; then
  cmake -S . -B build-clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DGLOSSA_WERROR=ON \
        -DGLOSSA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-clang -j"$jobs"
  (cd build-clang && ctest --output-on-failure -j"$jobs" -E "$long")
fi
# One clang++ build instrumented with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage (GLOSSA_FUZZ): the unit tests run in it, and the fuzz targets link libFuzzer's main.
if [ "${GLOSSA_SKIP_SANITIZERS:-0}" != 1 ] || [ "${GLOSSA_SKIP_FUZZ:-0}" != 1 ]; then
  cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOSSA_FUZZ=ON \
        -DGLOSSA_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
fi
if [ "${GLOSSA_SKIP_SANITIZERS:-0}" != 1 ]; then
  # Under the sanitizers (≈ 10× slower) the CLI contracts that render are left out too, and the
  # batch and cluster tests (40 renders; their job reader is fuzzed under ASan below).
  (cd build-asan && GLOSSA_CLI_QUICK=1 ctest --output-on-failure -j"$jobs" -E "$long|^batch$|cluster_recipes")
fi
# Every reader under libFuzzer, 30 s each, two at a time (tools/scripts/fuzz.sh; longer runs: docs/robustness.md).
if [ "${GLOSSA_SKIP_FUZZ:-0}" != 1 ]; then
  GLOSSA_FUZZ_BUILD=build-asan bash tools/scripts/fuzz.sh --ci
fi
