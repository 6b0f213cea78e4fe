// Band-limited interpolation (windowed sinc; Smith & Gossett 1984): the value of a sampled
// signal at any fractional sample position, low-passed at a fraction `cutoff` (0..1] of its
// Nyquist frequency, so it serves both for sample-rate conversion (cutoff = fs_out/fs_in when
// down-sampling) and for reading the waveguide's variable-rate output at fixed output times.
// Kaiser window (β = 8.6, ≈ −90 dB side lobes), `zero_crossings` on either side, tabulated.
#pragma once
#include <vector>

namespace glossa::acoustics {

class SincInterpolator {
public:
    explicit SincInterpolator(int zero_crossings = 12);
    int zeroCrossings() const { return zc_; }
    // x at fractional index u (samples outside [0, n) are zero).
    double at(const double* x, long n, double u, double cutoff) const;
    double kernel(double v) const;  // windowed sinc at v zero crossings (0 for |v| ≥ zc)

private:
    int zc_;
    static constexpr int kPerCrossing = 512;
    std::vector<double> table_;
};

// The same kernel tabulated per fractional phase (nearest of `phases` phases, each normalised to
// unity DC gain): a plain dot product per output sample, for fixed-cutoff conversions. With
// 4096 phases the timing error is < 1.3e-4 sample (≈ −85 dB at a quarter of the sample rate).
class PolyphaseInterpolator {
public:
    PolyphaseInterpolator(double cutoff, int zero_crossings = 12, int phases = 4096);
    double at(const double* x, long n, double u) const;

private:
    int taps_, half_, phases_;
    std::vector<double> table_;  // phases_+1 rows of taps_
};

// Converts uniformly sampled `x` from fs_in to fs_out (any ratio). The output has
// round(n·fs_out/fs_in) samples; sample i is at time i/fs_out.
std::vector<double> resample(const std::vector<double>& x, double fs_in_hz, double fs_out_hz, int zero_crossings = 12);

}  // namespace glossa::acoustics
