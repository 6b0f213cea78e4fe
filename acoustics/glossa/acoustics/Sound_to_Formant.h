// LPC formant tracking after Praat's "To Formant (burg)" (Boersma & Weenink, Praat,
// fon/Sound_to_Formant.cpp; ../shared/reference/formants.md), step by step:
//  1. resample to twice the ceiling (band-limited; Praat: FFT low-pass + sinc);
//  2. pre-emphasis from 50 Hz, s[i] −= exp(−2π·50·Δt)·s[i−1];
//  3. frames: n = 1 + ⌊(T − 2w)/Δ⌋, the first centred at x1 + (T − Δt − (n−1)Δ)/2, each a
//     Gaussian window of 2w: (exp(−48(i−mid)²/(N+1)²) − e^{−12})/(1 − e^{−12});
//  4. Burg LPC of order 2 × number of formants;
//  5. roots reflected into the unit circle; for Im z ≥ 0: F = |arg z|·f_N/π,
//     B = −ln|z|²·f_N/π, kept if 50 Hz ≤ F ≤ f_N − 50 Hz; sorted by frequency.
#pragma once
#include <functional>

#include "glossa/acoustics/FormantTrack.h"
#include "glossa/acoustics/Waveform.h"

namespace glossa::acoustics {

struct FormantAnalysis {
    double ceiling_hz = 5000;  // "maximum formant"
    double step_s = 0.005;     // time step (0: window/4, as Praat)
    double window_s = 0.025;   // Praat's window length (the Gaussian is twice as long)
    double formants = 5;       // number of formants (may be x.5: order = ⌊2·formants⌋)
    double preemphasis_hz = 50;
    void validate() const;  // throws std::invalid_argument
};

// Throws std::invalid_argument when the sound is empty or shorter than the LPC order needs.
// progress(fraction) every 100 frames (an exception thrown from it stops the analysis).
FormantTrack soundToFormants(const Waveform& sound, const FormantAnalysis& analysis = {},
                             const std::function<void(double)>& progress = {});

}  // namespace glossa::acoustics
