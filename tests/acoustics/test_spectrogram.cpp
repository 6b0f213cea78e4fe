// The spectrogram (Sound_to_Spectrogram) against analytic signals: a sine's peak band and its
// power (Parseval: ∫P df = A²/2), a linear chirp's instantaneous frequency, Praat's frame count.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "glossa/acoustics/Sound_to_Spectrogram.h"

using namespace glossa::acoustics;

namespace {

Waveform signal(double fs, double duration_s, auto&& value) {
    Waveform w;
    w.sample_rate_hz = fs;
    for (long n = 0; n < std::lround(duration_s * fs); ++n) w.samples.push_back(value(n / fs));
    return w;
}

int peakBand(const Spectrogram& sg, int frame) {
    int best = 0;
    for (int b = 1; b < sg.bands; ++b)
        if (sg.at(frame, b) > sg.at(frame, best)) best = b;
    return best;
}

}  // namespace

TEST(Spectrogram, PraatDefaultsFramesAndBands) {
    const Waveform w = signal(44100, 0.5, [](double) { return 0.0; });
    const Spectrogram sg = soundToSpectrogram(w);
    // n = 1 + ⌊(T − 2w)/Δ⌋ = 1 + ⌊(0.5 − 0.01)/0.002⌋ = 246, centred; 5000/20 = 250 bands.
    EXPECT_EQ(sg.frames, 246);
    EXPECT_NEAR(sg.t1_s + sg.time_s(sg.frames - 1), 0.5, 1e-9);  // symmetric
    EXPECT_EQ(sg.bands, 250);
    EXPECT_DOUBLE_EQ(sg.frequency_hz(0), 10);
}

TEST(Spectrogram, SinePeaksInItsBandWithItsPower) {
    const double A = 0.3, f = 1234;
    const Waveform w = signal(44100, 0.2, [&](double t) { return A * std::sin(2 * std::numbers::pi * f * t); });
    const Spectrogram sg = soundToSpectrogram(w);
    for (int k : {0, sg.frames / 2, sg.frames - 1}) {
        EXPECT_EQ(peakBand(sg, k), static_cast<int>(f / sg.df_hz)) << "frame " << k;
        double integral = 0;
        for (int b = 0; b < sg.bands; ++b) integral += sg.at(k, b) * sg.df_hz;
        EXPECT_NEAR(integral, A * A / 2, 0.01 * A * A / 2) << "frame " << k;
    }
}

TEST(Spectrogram, ChirpFollowsTheInstantaneousFrequency) {
    // f(t) = f0 + c·t, phase 2π(f0 t + c t²/2): 500 → 4500 Hz in 1 s at 16 kHz.
    const double f0 = 500, c = 4000;
    const Waveform w =
        signal(16000, 1.0, [&](double t) { return std::sin(2 * std::numbers::pi * (f0 * t + c * t * t / 2)); });
    const Spectrogram sg = soundToSpectrogram(w);
    for (int k = 0; k < sg.frames; k += 25) {
        const double expected_hz = f0 + c * sg.time_s(k);
        // Over the 10-ms window the chirp sweeps 40 Hz: the peak lies within a band of it.
        EXPECT_NEAR(sg.frequency_hz(peakBand(sg, k)), expected_hz, sg.df_hz) << "t = " << sg.time_s(k);
    }
}

TEST(Spectrogram, RejectsASoundShorterThanAWindow) {
    const Waveform w = signal(44100, 0.005, [](double) { return 0.0; });
    EXPECT_THROW(soundToSpectrogram(w), std::invalid_argument);
}
