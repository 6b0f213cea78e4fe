#!/usr/bin/python3
"""Renders /kak/ with glossa from Python, prints the vowel's formants and plots the formant track.

    /usr/bin/python3 tools/examples/kak.py [OUT.png]      (default kak_formants.png)

The vowel's formants are medians over the middle half of /a/: the exact formants of the rendered
area functions, and those glossa's Praat-compatible tracker reads from the sound."""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import glossa

here = os.path.dirname(os.path.abspath(__file__))
png = sys.argv[1] if len(sys.argv) > 1 else "kak_formants.png"

r = glossa.render(os.path.join(here, "..", "..", "scores", "examples", "kak.score"))
track = glossa.formants(r.audio, r.fs, ceiling=5000)  # what Praat would read from the sound

start, end, _ = next(s for s in r.segments if s[2] == "a")
lo, hi = start + (end - start) / 4, end - (end - start) / 4
exact = r.formants
in_a = (exact.time >= lo) & (exact.time <= hi)
in_a_audio = (track.time >= lo) & (track.time <= hi)
print(f"/kak/: {len(r.audio) / r.fs:.2f} s at {r.fs:.0f} Hz; /a/ from {start:.3f} to {end:.3f} s")
for k in range(3):
    print(f"F{k + 1} of /a/: {np.nanmedian(exact.f[in_a, k]):.0f} Hz exact, "
          f"{np.nanmedian(track.f[in_a_audio, k]):.0f} Hz from the sound")

fig, (ax_wave, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(7, 5), height_ratios=(1, 3))
ax_wave.plot(np.arange(len(r.audio)) / r.fs, r.audio, lw=0.4, color="0.3")
ax_wave.set_ylabel("Pa at 1 m")
for k in range(3):
    ax_f.plot(exact.time, exact.f[:, k], color=f"C{k}", label=f"F{k + 1} exact")
    ax_f.plot(track.time, track.f[:, k], ".", ms=2, color=f"C{k}", label=f"F{k + 1} tracked")
for s0, s1, ph in r.segments:
    ax_f.axvline(s0, color="0.8", lw=0.5)
    ax_f.text((s0 + s1) / 2, 3900, ph, ha="center")
ax_f.set_ylim(0, 4000)
ax_f.set_xlabel("time (s)")
ax_f.set_ylabel("frequency (Hz)")
ax_f.legend(ncol=3, fontsize=7, loc="center right")
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"wrote {png}")
