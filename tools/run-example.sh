#!/usr/bin/env bash
# Installs what is missing, builds glossa (Release) and runs the main job on a shipped example:
# the exact formants and the sound of a neutral vowel, and the sound of an /a/–/i/ glide.
# Output goes to out/ (WAV, CSV).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target glossa
mkdir -p out
echo "== glossa transfer acoustics/examples/uniform_17.5cm.csv"
build/tools/glossa transfer acoustics/examples/uniform_17.5cm.csv --spectrum out/uniform_spectrum.csv
build/tools/glossa tube acoustics/examples/uniform_17.5cm.csv -o out/uniform.wav
build/tools/glossa tube acoustics/examples/glide_a_i.csv -o out/glide_a_i.wav
build/tools/glossa tube acoustics/examples/velar_closure_release.csv -o out/velar_release.wav
echo "wrote out/uniform.wav, out/glide_a_i.wav, out/velar_release.wav, out/uniform_spectrum.csv"
