// Waveform: a mono signal with its own sample rate (no global rate anywhere in glossa).
// For rendered speech the samples are the radiated sound pressure in pascals at 1 m from the
// lips (p = ρ/(4πr)·dU_lips/dt, Flanagan 1972) until they are scaled for a sound file.
#pragma once
#include <vector>

namespace glossa::acoustics {

struct Waveform {
    double sample_rate_hz = 44100;
    std::vector<double> samples;

    double duration_s() const { return samples.empty() ? 0.0 : samples.size() / sample_rate_hz; }
};

// Largest |sample|.
double peakAbs(const Waveform& w);

}  // namespace glossa::acoustics
