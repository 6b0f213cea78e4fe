#!/usr/bin/env bash
# Installs what is missing, builds glossa (Release) and runs the main jobs on shipped examples:
# first the main one, a phoneme score (/kak/) rendered to speech through the biomechanical
# tongue; then the exact formants and the sound of a neutral vowel, an /a/–/i/ glide and a stop
# release; the tongue model drawn, and the tongue moved by GGP, STY and HG commands; then makes
# the Python module importable by /usr/bin/python3 (tools/scripts/install-python.sh) and runs its example.
# Output goes to out/ (WAV, CSV, TextGrid, SVG figures, PNG, and kak.html: open it in a browser to
# hear /kak/ and watch the tongue move).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target glossa glossa_python
mkdir -p out
echo "== glossa render scores/examples/kak.score"
build/tools/glossa render scores/examples/kak.score -o out/kak.wav --formants out/kak_formants.csv \
  --areas out/kak_areas.csv --motion out/kak_motion.csv --contours out/kak_contours.csv --textgrid out/kak.TextGrid --stats \
  --svg out/kak.svg --html out/kak.html
build/tools/glossa plot --wav out/kak.wav --formants out/kak_formants.csv --textgrid out/kak.TextGrid -o out/kak_spectrogram.svg
echo "== glossa transfer acoustics/examples/uniform_17.5cm.csv"
build/tools/glossa transfer acoustics/examples/uniform_17.5cm.csv --spectrum out/uniform_spectrum.csv
build/tools/glossa tube acoustics/examples/uniform_17.5cm.csv -o out/uniform.wav
build/tools/glossa tube acoustics/examples/glide_a_i.csv -o out/glide_a_i.wav
build/tools/glossa tube acoustics/examples/velar_closure_release.csv -o out/velar_release.wav
echo "== glossa model --svg out/tongue_model.svg"
build/tools/glossa model --svg out/tongue_model.svg
echo "== glossa simulate biomech/examples/ggp_sty_hg.csv"
build/tools/glossa simulate biomech/examples/ggp_sty_hg.csv -o out/motion.csv --contours out/contours.csv
echo "== glossa from Python: tools/examples/kak.py"
bash tools/scripts/install-python.sh build
/usr/bin/python3 tools/examples/kak.py out/kak_formants.png
echo "wrote out/: kak.wav kak.svg kak.html kak_spectrogram.svg kak_formants.csv kak_areas.csv kak_motion.csv kak_contours.csv kak.TextGrid uniform.wav glide_a_i.wav velar_release.wav uniform_spectrum.csv tongue_model.svg motion.csv contours.csv kak_formants.png"
