// Praat's Gaussian analysis window (Boersma & Weenink, Praat: fon/Sound_to_Formant.cpp,
// fon/Sound_and_Spectrogram.cpp): over n samples, (exp(−48(i−mid)²/(n+1)²) − e^{−12})/(1 − e^{−12}),
// i = 1…n, mid = (n+1)/2 — zero at both ends; it spans twice the "window length" Praat's
// dialogs name (the effective length). Used by the formant tracker and the spectrogram.
#pragma once
#include <cmath>
#include <vector>

namespace glossa::acoustics {

inline std::vector<double> gaussianWindow(long n) {
    std::vector<double> w(n);
    const double mid = 0.5 * (n + 1), edge = std::exp(-12.0);
    for (long i = 1; i <= n; ++i) {
        const double d = (i - mid) / (n + 1);
        w[i - 1] = (std::exp(-48.0 * d * d) - edge) / (1 - edge);
    }
    return w;
}

}  // namespace glossa::acoustics
