#!/usr/bin/env python3
"""compare_tracks.py GLOSSA.csv PRAAT.csv [--db 30] — glossa's formant track against Praat's.

GLOSSA.csv: `glossa formants` output. PRAAT.csv: ../shared/tools/praat/measure.sh output
(time,F1,F2,F3; NA = undefined). Frames are matched by time; a frame counts when both trackers
find the formant and glossa's intensity is within --db of the file's maximum. Prints one line per
formant: median and 90th-percentile relative difference (%), frames used. Standard library only.
"""
import argparse, csv, statistics, sys

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("glossa"); ap.add_argument("praat"); ap.add_argument("--db", type=float, default=30)
    a = ap.parse_args()
    g = list(csv.DictReader(open(a.glossa)))
    p = {round(float(r["time"]), 4): r for r in csv.DictReader(open(a.praat))}
    levels = [float(r["intensity_db"]) for r in g if r["intensity_db"]]
    if not levels: print("no voiced frames"); return 1
    top = max(levels)
    worst = 0.0
    for k in (1, 2, 3):
        d = []
        for r in g:
            t = round(float(r["time_s"]), 4)
            if t not in p or not r["intensity_db"] or float(r["intensity_db"]) < top - a.db: continue
            fg, fp = r[f"F{k}_hz"], p[t][f"F{k}"]
            if fg and fp != "NA": d.append(abs(float(fg) / float(fp) - 1) * 100)
        if not d: print(f"F{k}: no common frames"); continue
        d.sort(); med = statistics.median(d); worst = max(worst, med)
        print(f"F{k}: median {med:.3f} %  p90 {d[int(0.9 * (len(d) - 1))]:.3f} %  frames {len(d)}")
    print(f"worst median {worst:.3f} %")
    return 0

sys.exit(main())
