#include "glossa/acoustics/Sound_to_Spectrogram.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "glossa/acoustics/GaussianWindow.h"

namespace glossa::acoustics {

void SpectrogramAnalysis::validate() const {
    if (!(window_s > 0) || !(max_frequency_hz > 0) || !(time_step_s > 0) || !(frequency_step_hz > 0))
        throw std::invalid_argument("spectrogram: window, maximum frequency and steps must be positive");
}

double Spectrogram::maxPower() const { return power.empty() ? 0.0 : *std::max_element(power.begin(), power.end()); }

namespace {

// |Σ y_n e^{−iωn}|² by Goertzel's second-order recurrence.
double goertzelPower(const std::vector<double>& y, double omega) {
    const double c = 2 * std::cos(omega);
    double s1 = 0, s2 = 0;
    for (double v : y) {
        const double s0 = v + c * s1 - s2;
        s2 = s1;
        s1 = s0;
    }
    return s1 * s1 + s2 * s2 - c * s1 * s2;
}

}  // namespace

Spectrogram soundToSpectrogram(const Waveform& sound, const SpectrogramAnalysis& a) {
    a.validate();
    const double fs = sound.sample_rate_hz, T = sound.duration_s();
    const int n_window = std::max(2, static_cast<int>(std::lround(2 * a.window_s * fs)));
    if (static_cast<int>(sound.samples.size()) < n_window)
        throw std::invalid_argument("spectrogram: the sound is shorter than one analysis window");
    Spectrogram sg;
    sg.dt_s = a.time_step_s;
    sg.frames = 1 + static_cast<int>(std::floor((T - 2 * a.window_s) / a.time_step_s + 1e-9));
    sg.t1_s = 0.5 * (T - (sg.frames - 1) * a.time_step_s);
    sg.df_hz = a.frequency_step_hz;
    sg.f1_hz = 0.5 * a.frequency_step_hz;
    sg.bands = std::max(1, static_cast<int>(std::floor(std::min(a.max_frequency_hz, fs / 2) / a.frequency_step_hz)));
    const std::vector<double> w = gaussianWindow(n_window);
    double sum_w2 = 0;
    for (double v : w) sum_w2 += v * v;
    const double norm = 2 / (fs * sum_w2);
    sg.power.resize(static_cast<size_t>(sg.frames) * sg.bands);
    std::vector<double> y(n_window);
    const long n_samples = static_cast<long>(sound.samples.size());
    for (int k = 0; k < sg.frames; ++k) {
        const long first = std::lround(sg.time_s(k) * fs) - n_window / 2;
        for (int i = 0; i < n_window; ++i) {
            const long j = first + i;
            y[i] = (j >= 0 && j < n_samples) ? w[i] * sound.samples[j] : 0.0;
        }
        for (int b = 0; b < sg.bands; ++b)
            sg.power[static_cast<size_t>(k) * sg.bands + b] =
                norm * goertzelPower(y, 2 * std::numbers::pi * sg.frequency_hz(b) / fs);
    }
    return sg;
}

}  // namespace glossa::acoustics
