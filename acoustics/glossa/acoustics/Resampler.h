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

private:
    double kernel(double v) const;  // windowed sinc at v zero crossings, |v| < zc
    int zc_;
    static constexpr int kPerCrossing = 512;
    std::vector<double> table_;
};

// Converts uniformly sampled `x` from fs_in to fs_out (any ratio). The output has
// round(n·fs_out/fs_in) samples; sample i is at time i/fs_out.
std::vector<double> resample(const std::vector<double>& x, double fs_in_hz, double fs_out_hz,
                             int zero_crossings = 12);

}  // namespace glossa::acoustics
