#!/usr/bin/env bash
# Installs what glossa needs on Debian 12, only the packages that are missing.
# Build: compilers (g++ and clang++; clang-format for tools/scripts/format.sh), CMake, Eigen, SuiteSparse,
#        SUNDIALS, libsndfile, CLI11, toml++, NLopt, GoogleTest, Google Benchmark; pybind11 with
#        python3-dev and numpy (the Python module, tools/python).
# Checking: Praat (reference formant tracker), sox, espeak-ng, Debian's python3 with numpy/matplotlib
#        (figures and helper scripts); clang with libFuzzer (tools/scripts/fuzz.sh), GNU Parallel (the
#        cluster recipe's test); for the figures: librsvg2-bin (rsvg-convert: SVG → PNG),
#        libxml2-utils (xmllint: the tests' XML check), chromium and nodejs (the HTML viewer's
#        headless-browser test, tests/viewer/test_viewer.mjs, needs no npm package).
set -euo pipefail
packages=(
  build-essential clang clang-format cmake pkg-config
  libeigen3-dev libsuitesparse-dev libsundials-dev libsndfile1-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libnlopt-cxx-dev libpng-dev
  libgtest-dev googletest libbenchmark-dev
  pybind11-dev python3-pybind11 python3-dev
  praat sox espeak-ng python3 python3-numpy python3-matplotlib
  clang libclang-rt-14-dev parallel
  librsvg2-bin libxml2-utils chromium nodejs
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
