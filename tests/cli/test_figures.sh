#!/usr/bin/env bash
# Figures and the viewer: `glossa render --svg/--html`, every `glossa plot` mode and `glossa
# model --svg` write well-formed XML (xmllint) that librsvg converts to PNG (rsvg-convert); the
# /kak/ figure holds the walls, both /k/ contours and the vowel's, the trajectories, the axes and
# the legend; bad plot input is FILE:LINE, exit 2, no output; the HTML viewer passes its
# headless-Chromium test (tests/viewer/test_viewer.mjs).
# Usage: test_figures.sh GLOSSA SOURCE_DIR [KEEP_DIR]   (KEEP_DIR: keep the outputs there)
set -u
G=${1:?usage: test_figures.sh GLOSSA SOURCE_DIR [KEEP_DIR]}
S=${2:?source dir}
if [ -n "${3:-}" ]; then T=$3; mkdir -p "$T"; else T=$(mktemp -d); trap 'rm -rf "$T"' EXIT; fi
pass=0; fail=0
ok()  { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
for tool in xmllint rsvg-convert chromium node; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is not installed (bash tools/scripts/install-deps.sh)"; exit 1; }
done
valid() {  # SVG file: well-formed, an <svg> root, converts to PNG
  xmllint --noout "$1" 2>"$T/xml.err" || { bad "$1: not well-formed XML: $(head -2 "$T/xml.err")"; return; }
  [ "$(xmllint --xpath 'local-name(/*)' "$1")" = svg ] || { bad "$1: root is not <svg>"; return; }
  ! grep -oE '(https?|ftp)://[^"]*' "$1" | grep -vqE '^http://www\.w3\.org/(2000/svg|1999/xlink)$' \
    || { bad "$1: refers to the network"; return; }
  rsvg-convert -f png -o "$1.png" "$1" 2>"$T/rsvg.err" && [ -s "$1.png" ] && [ ! -s "$T/rsvg.err" ] \
    || { bad "$1: rsvg-convert: $(cat "$T/rsvg.err")"; return; }
  ok
}
has() {  # file, fixed string, what
  grep -qF -- "$2" "$1" && ok || bad "$1 lacks $3 ('$2')"
}

"$G" plot --help | grep -qi usage && ok || bad "plot --help"
K="$S/scores/examples/kak.score"
"$G" render "$K" -o "$T/kak.wav" --svg "$T/kak.svg" --html "$T/kak.html" --formants "$T/kak_f.csv" \
  --areas "$T/kak_a.csv" --motion "$T/kak_m.csv" --contours "$T/kak_c.csv" --textgrid "$T/kak.TextGrid" 2>/dev/null \
  && ok || bad "render --svg --html"
"$G" render "$K" -o "$T/kak2.wav" --rate 2 --contours "$T/kak2_c.csv" --textgrid "$T/kak2.TextGrid" 2>/dev/null \
  && ok || bad "render --rate 2"
valid "$T/kak.svg"
# /kak/: the contours at k, a and the second k, the walls, four trajectories, axes, scale, legend.
[ "$(grep -c '<title>contour of k at' "$T/kak.svg")" -eq 2 ] && ok || bad "kak.svg: two /k/ contours"
[ "$(grep -c '<title>contour of a at' "$T/kak.svg")" -eq 1 ] && ok || bad "kak.svg: one /a/ contour"
# Each contour at its segment's kinematic target (the frame within it where the surface points'
# mean speed, by central differences over the --contours file, is least), drawn as the curve the area function uses.
/usr/bin/python3 - "$T/kak.svg" "$T/kak_c.csv" "$T/kak.TextGrid" <<'PY' && ok || bad "kak.svg: a contour not at its segment's slowest frame, or not the Catmull–Rom curve"
import collections, math, re, sys
drawn = [(p, float(t)) for p, t in re.findall(r"<title>contour of (\S+) at ([0-9.]+) s</title>", open(sys.argv[1]).read())]
frames = collections.OrderedDict()
for line in open(sys.argv[2]).read().split("\n")[1:]:
    if line:
        t, _, x, y = line.split(",")
        frames.setdefault(float(t), []).append((float(x), float(y)))
times, shapes = list(frames), list(frames.values())
tg = open(sys.argv[3]).read()
segs = [(float(a), float(b), c) for a, b, c in re.findall(r'xmin = ([0-9.]+)\s+xmax = ([0-9.]+)\s+text = "([^"]*)"', tg)]
def speed(k):
    a, b = max(k - 1, 0), min(k + 1, len(times) - 1)
    return sum(math.dist(p, q) for p, q in zip(shapes[a], shapes[b])) / len(shapes[k]) / (times[b] - times[a])
targets = []
for a, b, label in segs:
    if label in ("", "_"):
        continue
    inside = [k for k in range(len(times)) if a <= times[k] <= b]
    targets.append((label, times[min(inside, key=speed)]))
assert len(drawn) == len(targets), (drawn, targets)
# Each contour drawn as the area function sees the surface: the Catmull–Rom curve, 4 points per chord.
for pts in re.findall(r'points="([^"]*)"[^>]*><title>contour of', open(sys.argv[1]).read()):
    assert len(pts.split()) == 4 * (len(shapes[0]) - 1) + 1, len(pts.split())
for (p, t), (label, expected) in zip(drawn, targets):
    assert p == label and abs(t - expected) < 1e-3, (p, t, label, expected)
PY
for w in incisor_palate_velum_pharynx lower_incisor_floor anterior_laryngopharynx larynx lips; do
  has "$T/kak.svg" "<title>$w</title>" "the wall $w"
done
for l in TT TB TD TR; do has "$T/kak.svg" "<title>$l trajectory</title>" "the $l trajectory"; done
has "$T/kak.svg" "x (mm, towards the lips)" "the x axis label"
has "$T/kak.svg" "y (mm, up)" "the y axis label"
has "$T/kak.svg" ">10 mm</text>" "the scale bar"
has "$T/kak.svg" ">contour at k2 at" "the legend's second /k/"

"$G" model --svg "$T/model.svg" >/dev/null && valid "$T/model.svg" || bad "model --svg"
has "$T/model.svg" "x (mm, towards the lips)" "axes"
has "$T/model.svg" ">10 mm</text>" "the scale bar"

# Every plot mode, each with --png.
"$G" plot --wav "$T/kak.wav" --formants "$T/kak_f.csv" --textgrid "$T/kak.TextGrid" -o "$T/spec.svg" --png "$T/spec.png" && ok || bad "plot --wav"
"$G" plot --areas "$T/kak_a.csv" -o "$T/areas.svg" --png "$T/areas.png" && ok || bad "plot --areas"
"$G" plot --motion "$T/kak_m.csv" -o "$T/motion.svg" --png "$T/motion.png" && ok || bad "plot --motion"
"$G" plot --compare "$T/kak_c.csv" "$T/kak2_c.csv" --textgrid "$T/kak.TextGrid" "$T/kak2.TextGrid" \
  --labels "kak, rate 1" "kak, rate 2" -o "$T/compare.svg" --png "$T/compare.png" && ok || bad "plot --compare"
for f in spec areas motion compare; do
  valid "$T/$f.svg"
  [ "$(head -c 8 "$T/$f.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && ok || bad "$f.png is not a PNG"
done
has "$T/spec.svg" "frequency (Hz)" "the frequency axis"
has "$T/spec.svg" "data:image/png;base64," "the spectrogram image"
[ "$(grep -c '<circle' "$T/spec.svg")" -gt 100 ] && ok || bad "spec.svg: the formant track"
# The embedded PNG, decoded independently (Python's zlib and CRC-32): chunks, size, pixels.
/usr/bin/python3 - "$T/spec.svg" <<'PY' && ok || bad "spec.svg: the embedded spectrogram PNG does not decode"
import base64, re, struct, sys, zlib
png = base64.b64decode(re.search(r'href="data:image/png;base64,([^"]+)"', open(sys.argv[1]).read()).group(1))
assert png[:8] == b"\x89PNG\r\n\x1a\n"
p, chunks = 8, {}
while p < len(png):
    n, kind = struct.unpack(">I4s", png[p:p + 8])
    body = png[p + 8:p + 8 + n]
    assert struct.unpack(">I", png[p + 8 + n:p + 12 + n])[0] == zlib.crc32(kind + body), kind
    chunks[kind] = chunks.get(kind, b"") + body
    p += 12 + n
w, h, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
raw = zlib.decompress(chunks[b"IDAT"])
assert (w, h, depth, colour) == (321, 250, 8, 0), (w, h, depth, colour)  # 0.65 s: 1 + (0.65 − 0.01)/0.002 frames, 250 bands, grey
assert len(raw) == h * (w + 1)
rows, prev = [], bytearray(w)  # the five PNG filters undone (W3C PNG §9), one byte per pixel
for y in range(h):
    kind, line = raw[y * (w + 1)], bytearray(raw[y * (w + 1) + 1:(y + 1) * (w + 1)])
    for x in range(w):
        a, b, c = line[x - 1] if x else 0, prev[x], prev[x - 1] if x else 0
        pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
        pred = [0, a, b, (a + b) // 2, a if pa <= pb and pa <= pc else b if pb <= pc else c][kind]
        line[x] = (line[x] + pred) & 0xFF
    rows.append(line)
    prev = line
pixels = b"".join(rows)
assert min(pixels) < 100 < 250 < max(pixels) + 6  # dark and white cells
assert len(png) < 0.8 * h * (w + 1), len(png)  # compressed
PY
has "$T/areas.svg" "distance from the glottis (cm)" "the distance axis"
has "$T/areas.svg" "area (cm²)" "the colour bar"
has "$T/motion.svg" "speed (cm/s)" "the speed axis"
[ "$(grep -c '<title>contour of k at' "$T/compare.svg")" -eq 4 ] && ok || bad "compare.svg: two /k/ contours per panel"

# Bad input: FILE:LINE, exit 2, neither figure nor PNG.
printf 'time_s,intensity_db,F1_hz,B1_hz\n0.01,60,500,80\n0.02,60,abc,80\n' >"$T/bad_f.csv"
"$G" plot --wav "$T/kak.wav" --formants "$T/bad_f.csv" -o "$T/bad.svg" --png "$T/bad.png" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -qE "^$T/bad_f.csv:3: " "$T/err" && [ ! -e "$T/bad.svg" ] && [ ! -e "$T/bad.png" ] \
  && ok || bad "plot bad formants: exit $rc '$(cat "$T/err")'"
head -3 "$T/kak_c.csv" | sed '3s/^\([^,]*\),1,/\1,7,/' >"$T/bad_c.csv"
"$G" plot --compare "$T/bad_c.csv" "$T/kak2_c.csv" --textgrid "$T/kak.TextGrid" "$T/kak2.TextGrid" -o "$T/bad.svg" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && grep -qE "^$T/bad_c.csv:3: " "$T/err" && [ ! -e "$T/bad.svg" ] && ok || bad "plot bad contours: exit $rc '$(cat "$T/err")'"
"$G" plot --areas "$T/kak_a.csv" --motion "$T/kak_m.csv" -o "$T/bad.svg" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && [ ! -e "$T/bad.svg" ] && ok || bad "plot with two modes: exit $rc"
# A converter that fails: one line with its own message, neither figure nor PNG.
mkdir -p "$T/bin"
printf '#!/bin/sh\necho "rsvg-convert: Error reading SVG: broken" >&2\nexit 1\n' >"$T/bin/rsvg-convert"
chmod +x "$T/bin/rsvg-convert"
PATH="$T/bin:$PATH" "$G" plot --wav "$T/kak.wav" -o "$T/bad.svg" --png "$T/bad.png" 2>"$T/err"; rc=$?
[ $rc -ne 0 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -q "rsvg-convert: Error reading SVG: broken" "$T/err" \
  && [ ! -e "$T/bad.svg" ] && [ ! -e "$T/bad.png" ] && ok || bad "plot with a failing converter: exit $rc '$(cat "$T/err")'"

# The viewer: self-contained (no http, no external src), then the browser test.
grep -qE '(src|href)="https?:' "$T/kak.html" && bad "kak.html refers to the network" || ok
has "$T/kak.html" "data:audio/wav;base64," "the embedded WAV"
timeout 90 node "$S/tests/viewer/test_viewer.mjs" "$T/kak.html" "$T/kak.wav" "$T/viewer.png" && ok || bad "viewer in Chromium"
[ -s "$T/viewer.png" ] && ok || bad "viewer screenshot"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
