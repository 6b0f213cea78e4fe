#!/usr/bin/python3
"""rate_study.py — the seed paper's speaking-rate experiment (Perrier et al. 2003, §3.2).

    tools/experiments/rate_study.py [--glossa build/tools/glossa] [--rates 1,1.5,2,3] [--out out/rate_study]
                                    [--praat ../shared/tools/praat/measure.sh] [--targets TABLE] [--contact curve|nodes]
                                    [--transitions scaled|fixed]

Renders /kak/ and /kik/ (scores/examples) at each rate with the same targets (`glossa render
--rate`), then writes OUT/rate_study.csv — per score and rate: the vowel's formants over its
middle half (glossa's Praat-compatible tracker on the audio, and the exact formants of the area
functions), the dorsum (TD) and tip (TT) positions at the vowel's midpoint, the vowel's
duration, its level (dB re full scale) and periodicity (largest normalised autocorrelation at
F0 lags; voiced ≥ 0.45) over the middle half, with Praat (when its harness is found) the same
medians by Praat and the vowel's distance to the schwa (a sustained `_ @ _`, also by Praat) in
the F1–F2 plane in Bark (Traunmüller 1990), the dorsum's vertical excursion over the utterance
(TD, max − min), every muscle's peak force (N), and per /k/ (k1 before the vowel, k2 after it)
the narrowest section reached in its segment (cm², from the area functions), how long the tract
is occluded in it (narrowest section < 0.001 cm², the waveguide's occlusion; ms) and the peak
contact force (N) — the same as a Markdown table in OUT/rate_study.md — and OUT/rate_study.svg (and .png): the
mid-sagittal contours at the vowel's midpoint and the TD trajectories among the palate and
pharynx walls, normal against fast, like the seed's Figure 6 (needs Debian's
python3-matplotlib; the CSV is written without it). Standard library otherwise.
"""
import argparse, csv, json, math, os, statistics, subprocess, sys, wave

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = HERE[: HERE.rindex(os.sep + "tools")]  # the checkout: the folder holding tools/


def bark(f):
    return 26.81 * f / (1960 + f) - 0.53  # Traunmüller (1990)


def praat_medians(praat, wav, t0, t1):
    out = wav + ".praat.csv"
    subprocess.run([praat, wav, out, "5000"], check=True, stdout=subprocess.DEVNULL)
    rows = [r for r in csv.DictReader(open(out)) if t0 <= float(r[next(iter(r))]) <= t1]
    keys = list(rows[0].keys())
    def col(k):
        name = next(c for c in keys if c.lower().startswith(f"f{k}"))
        return statistics.median(float(r[name]) for r in rows if r[name] not in ("", "--undefined--"))
    return [col(k) for k in (1, 2, 3)]


def render(glossa, score, rate, out, tag, a):
    files = {k: os.path.join(out, f"{tag}.{k}")
             for k in ("wav", "areaformants.csv", "motion.csv", "contours.csv", "TextGrid", "forces.csv", "areas.csv")}
    subprocess.run([glossa, "render", score, "-o", files["wav"], "--rate", str(rate), "--formants", files["areaformants.csv"],
                    "--motion", files["motion.csv"], "--contours", files["contours.csv"], "--textgrid", files["TextGrid"],
                    "--forces", files["forces.csv"], "--areas", files["areas.csv"], "--contact", a.contact]
                   + (["--targets", a.targets] if a.targets else [])
                   + (["--transitions", a.transitions] if a.transitions else []),
                   check=True)
    subprocess.run([glossa, "formants", files["wav"], "-o", os.path.join(out, f"{tag}.audioformants.csv")], check=True)
    files["audioformants.csv"] = os.path.join(out, f"{tag}.audioformants.csv")
    return files


def intervals(textgrid, phoneme):
    lines = [l.strip() for l in open(textgrid, encoding="utf-8")]
    return [(float(lines[i - 2].split("=")[1]), float(lines[i - 1].split("=")[1]))
            for i, l in enumerate(lines) if l == f'text = "{phoneme}"']


def vowel_interval(textgrid, vowel):
    found = intervals(textgrid, vowel)
    if not found: raise SystemExit(f"{textgrid}: no segment {vowel}")
    return found[0]


OCCLUSION_CM2 = 0.001  # the waveguide's occlusion threshold (docs/acoustics.md)


def closures(files, stop="k"):
    """Per stop segment: the narrowest section in it (cm²), the time the tract is occluded in it
    (ms, frames whose narrowest section is below OCCLUSION_CM2) and the peak contact force (N)."""
    narrowest = {}
    for r in csv.DictReader(open(files["areas.csv"])):
        t = float(r["time_s"])
        narrowest[t] = min(narrowest.get(t, math.inf), float(r["area_cm2"]))
    times = sorted(narrowest)
    frame = times[1] - times[0] if len(times) > 1 else 0.0
    contact = {float(r["time_s"]): float(r["contact_n"]) for r in csv.DictReader(open(files["forces.csv"]))}
    out = []
    for t0, t1 in intervals(files["TextGrid"], stop):
        inside = [t for t in times if t0 <= t < t1]
        out += [round(min(narrowest[t] for t in inside), 4),
                round(1000 * frame * sum(narrowest[t] < OCCLUSION_CM2 for t in inside)),
                round(max((v for t, v in contact.items() if t0 <= t < t1), default=0.0), 2)]
    return out


def medians(path, t0, t1):
    rows = [r for r in csv.DictReader(open(path)) if t0 <= float(r["time_s"]) <= t1]
    return [statistics.median(float(r[f"F{k}_hz"]) for r in rows if r[f"F{k}_hz"]) for k in (1, 2, 3)]


def voicing(wav, t0, t1):
    """The vowel's level (dB re full scale) and periodicity — the largest normalised
    autocorrelation at lags of 2.5–16 ms (F0 60–400 Hz) — over [t0, t1]: ≥ 0.45 counts as voiced
    (Praat's default voicing threshold)."""
    with wave.open(wav) as w:
        fs, n, width = w.getframerate(), w.getnframes(), w.getsampwidth()
        data = w.readframes(n)
    full = float(1 << (8 * width - 1))
    x = [v / full for v in memoryview(data).cast({2: "h", 4: "i"}[width])][int(t0 * fs):int(t1 * fs)]
    energy = sum(v * v for v in x)
    level = 10 * math.log10(max(energy / max(len(x), 1), 1e-20))
    best = 0.0
    for lag in range(int(fs / 400), min(int(fs / 60), len(x) // 2)):
        a, b = x[:-lag], x[lag:]
        den = math.sqrt(sum(v * v for v in a) * sum(v * v for v in b))
        if den > 0: best = max(best, sum(p * q for p, q in zip(a, b)) / den)
    return level, best


def at(path, t, cols):
    rows = list(csv.DictReader(open(path)))
    r = min(rows, key=lambda r: abs(float(r["time_s"]) - t))
    return [float(r[c]) for c in cols]


def figure(results, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("rate_study: no matplotlib (apt-get install python3-matplotlib): CSV only", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, len(results), figsize=(6 * len(results), 5.5))
    model = json.load(open(os.path.join(ROOT, "biomech", "data", "tongue2d.json")))
    for ax, (name, runs) in zip(axes, results.items()):
        for wall in model["walls"]:  # palate, velum, pharynx; lower incisor and floor
            ax.plot([1e3 * p[0] for p in wall["points"]], [1e3 * p[1] for p in wall["points"]], color="0.6", lw=1.5)
        for (rate, files, mid), style in zip(runs, ("-", "--", ":", "-.")):
            rows = [r for r in csv.DictReader(open(files["contours.csv"]))]
            times = sorted({float(r["time_s"]) for r in rows})
            t = min(times, key=lambda x: abs(x - mid))
            pts = [(float(r["x_mm"]), float(r["y_mm"])) for r in rows if abs(float(r["time_s"]) - t) < 1e-9]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "k" + style, label=f"contour at the vowel's middle, rate {rate}")
            m = list(csv.DictReader(open(files["motion.csv"])))
            ax.plot([float(r["TD_x_mm"]) for r in m], [float(r["TD_y_mm"]) for r in m], "C0" + style, lw=0.8, label=f"TD trajectory, rate {rate}")
        ax.set_title(f"/{name}/"); ax.set_xlabel("x (mm, towards the lips)"); ax.set_ylabel("y (mm)")
        ax.set_aspect("equal"); ax.grid(alpha=0.3); ax.legend(fontsize=7)
    fig.tight_layout(); fig.savefig(os.path.join(out, "rate_study.svg")); fig.savefig(os.path.join(out, "rate_study.png"), dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--glossa", default=os.path.join(ROOT, "build", "tools", "glossa"))
    ap.add_argument("--rates", default="1,1.5,2,3")
    ap.add_argument("--praat", default=os.path.join(ROOT, "..", "shared", "tools", "praat", "measure.sh"),
                    help="Praat harness (measure.sh WAV OUT.csv CEILING); skipped when absent")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "rate_study"))
    ap.add_argument("--targets", help="phoneme target table (default: glossa's scores/data/targets.toml)")
    ap.add_argument("--contact", default="curve", choices=["curve", "nodes"],
                    help="where the palate stops the tongue (glossa render --contact)")
    ap.add_argument("--transitions", choices=["scaled", "fixed"],
                    help="λ transition times at a faster rate (glossa render --transitions; default: the program's)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rates = [float(r) for r in a.rates.split(",")]
    table, results = [], {}
    praat = a.praat if os.path.exists(a.praat) else None
    schwa = None
    if praat:  # the reference schwa: the rest posture sustained, by Praat over its middle half
        sc = os.path.join(a.out, "schwa.score")
        with open(sc, "w") as fh: fh.write("0 0.1 _\n0.1 0.6 @\n0.6 0.7 _\nf0 0 120\nf0 0.7 100\n")
        sf = render(a.glossa, sc, 1, a.out, "schwa", a)
        schwa = praat_medians(praat, sf["wav"], 0.225, 0.475)
    for name, vowel in (("kak", "a"), ("kik", "i")):
        results[name] = []
        for rate in rates:
            files = render(a.glossa, os.path.join(ROOT, "scores", "examples", f"{name}.score"), rate, a.out, f"{name}_rate{rate:g}", a)
            v0, v1 = vowel_interval(files["TextGrid"], vowel)
            q = 0.25 * (v1 - v0)
            audio, exact = medians(files["audioformants.csv"], v0 + q, v1 - q), medians(files["areaformants.csv"], v0 + q, v1 - q)
            td_tt = at(files["motion.csv"], 0.5 * (v0 + v1), ["TD_x_mm", "TD_y_mm", "TT_x_mm", "TT_y_mm"])
            level, periodicity = voicing(files["wav"], v0 + q, v1 - q)
            pf = praat_medians(praat, files["wav"], v0 + q, v1 - q) if praat else [float("nan")] * 3
            dist = math.hypot(bark(pf[0]) - bark(schwa[0]), bark(pf[1]) - bark(schwa[1])) if praat else float("nan")
            td_y = [float(r["TD_y_mm"]) for r in csv.DictReader(open(files["motion.csv"]))]
            forces = list(csv.DictReader(open(files["forces.csv"])))
            muscles = [c for c in forces[0] if c.endswith("_n") and c != "contact_n"]
            peaks = [round(max(float(r[c]) for r in forces), 1) for c in muscles + ["contact_n"]]
            table.append([name, rate, round(1000 * (v1 - v0)), *[round(f) for f in audio], *[round(f) for f in exact],
                          *[round(f) for f in pf], round(dist, 3), *[round(c, 2) for c in td_tt], round(max(td_y) - min(td_y), 2),
                          round(level, 1), round(periodicity, 2), *peaks, *closures(files)])
            results[name].append((rate, files, 0.5 * (v0 + v1)))
    path = os.path.join(a.out, "rate_study.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        if schwa: fh.write(f"# schwa by Praat: F1 {schwa[0]:.0f} Hz, F2 {schwa[1]:.0f} Hz, F3 {schwa[2]:.0f} Hz\n")
        w.writerow(["score", "rate", "vowel_ms", "F1_audio_hz", "F2_audio_hz", "F3_audio_hz", "F1_area_hz", "F2_area_hz", "F3_area_hz",
                    "F1_praat_hz", "F2_praat_hz", "F3_praat_hz", "bark_distance_to_schwa",
                    "TD_x_mm", "TD_y_mm", "TT_x_mm", "TT_y_mm", "TD_excursion_mm", "level_dbfs", "periodicity"]
                   + [f"peak_{c}" for c in muscles + ["contact_n"]]
                   + [f"k{i}_{q}" for i in (1, 2) for q in ("narrowest_cm2", "occluded_ms", "peak_contact_n")])
        w.writerows(table)
    write_markdown(os.path.join(a.out, "rate_study.md"), path, schwa)
    figure(results, a.out)
    print(open(path).read(), end="")


def write_markdown(md, path, schwa):
    """OUT/rate_study.md: the CSV as a table for docs/results.md (tools/scripts/results.sh), each
    score's change against its first rate beside the value."""
    rows = list(csv.DictReader(line for line in open(path) if not line.startswith("#")))
    def change(r, first, key, fmt):
        v, v0 = float(r[key]), float(first[key])
        return fmt.format(v) if r is first else fmt.format(v) + f" ({v - v0:+.0f})"
    with open(md, "w") as fh:
        if schwa: fh.write(f"Schwa (sustained rest posture, Praat): {schwa[0]:.0f} / {schwa[1]:.0f} Hz.\n\n")
        fh.write("| score | rate | vowel (ms) | F1, F2 Praat (Hz, change) | distance to schwa (Bark, change) | F1, F2 exact (Hz) "
                 "| TD excursion (mm) | /k/ before: occluded (ms), peak contact (N) | /k/ after | peak STY, GGP, HG (N) |\n")
        fh.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            first = next(q for q in rows if q["score"] == r["score"])
            d, d0 = float(r["bark_distance_to_schwa"]), float(first["bark_distance_to_schwa"])
            dist = f"{d:.3f}" if r is first else f"{d:.3f} ({100 * (d - d0) / d0:+.0f} %)"
            fh.write(f"| {r['score']} | {float(r['rate']):g} | {r['vowel_ms']} | {change(r, first, 'F1_praat_hz', '{:.0f}')}, "
                     f"{change(r, first, 'F2_praat_hz', '{:.0f}')} | {dist} | {r['F1_area_hz']}, {r['F2_area_hz']} "
                     f"| {r['TD_excursion_mm']} | {r['k1_occluded_ms']}, {r['k1_peak_contact_n']} "
                     f"| {r['k2_occluded_ms']}, {r['k2_peak_contact_n']} | {r['peak_STY_n']}, {r['peak_GGP_n']}, {r['peak_HG_n']} |\n")


main()
