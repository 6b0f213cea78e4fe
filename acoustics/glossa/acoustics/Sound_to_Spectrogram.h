// Sound_to_Spectrogram: the short-time power spectral density of a sound, with the defaults of
// Praat's "To Spectrogram" (Boersma & Weenink, Praat, fon/Sound_and_Spectrogram.cpp): a Gaussian
// window of effective length 5 ms (GaussianWindow.h: physically twice as long), 0–5 kHz, time step 2 ms, frequency step
// 20 Hz; 50 dB of dynamic range when drawn.
// Each frame's spectrum is evaluated at the centres of its frequency bands by Goertzel's
// recurrence (a DFT at any frequency, no FFT length to pad to) and normalised as a one-sided
// density: P(f) = 2·|Σ w_n x_n e^{−i2πfn/fs}|² / (fs·Σ w_n²), so that ∫₀^{fs/2} P df equals the
// window-weighted mean square of the frame (Parseval) — a sine of amplitude A gives A²/2.
#pragma once
#include <cstddef>
#include <vector>

#include "glossa/acoustics/Waveform.h"

namespace glossa::acoustics {

struct SpectrogramAnalysis {
    double window_s = 0.005;  // effective length; the Gaussian spans twice this
    double max_frequency_hz = 5000;
    double time_step_s = 0.002;
    double frequency_step_hz = 20;
    void validate() const;  // throws std::invalid_argument
};

struct Spectrogram {
    double t1_s = 0, dt_s = 0;    // centre of the first frame, frame step
    double f1_hz = 0, df_hz = 0;  // centre of the first band, band width
    int frames = 0, bands = 0;
    std::vector<double> power;  // frames × bands, row-major by frame: (unit of the samples)²/Hz

    double at(int frame, int band) const { return power[static_cast<size_t>(frame) * bands + band]; }
    double time_s(int frame) const { return t1_s + frame * dt_s; }
    double frequency_hz(int band) const { return f1_hz + band * df_hz; }
    double maxPower() const;
};

// Frames centred as Praat centres them: n = 1 + ⌊(T − 2w)/Δ⌋ frames, symmetric in the sound.
// Bands stop at min(max_frequency_hz, fs/2). Throws std::invalid_argument when the sound is
// shorter than one window.
Spectrogram soundToSpectrogram(const Waveform& sound, const SpectrogramAnalysis& analysis = {});

}  // namespace glossa::acoustics
