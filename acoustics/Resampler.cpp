#include "glossa/acoustics/Resampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glossa::acoustics {
namespace {

double besselI0(double x) {  // power series; converges fast for the β used here
    double sum = 1, term = 1;
    for (int k = 1; k < 60; ++k) {
        term *= (x / (2 * k)) * (x / (2 * k));
        sum += term;
        if (term < 1e-17 * sum) break;
    }
    return sum;
}

}  // namespace

SincInterpolator::SincInterpolator(int zero_crossings) : zc_(zero_crossings) {
    constexpr double beta = 8.6;
    const int n = zc_ * kPerCrossing + 2;
    table_.resize(n);
    for (int i = 0; i < n; ++i) {
        const double v = static_cast<double>(i) / kPerCrossing;
        const double r = v / zc_;
        const double w = (r < 1) ? besselI0(beta * std::sqrt(1 - r * r)) / besselI0(beta) : 0.0;
        const double s = (v == 0) ? 1.0 : std::sin(std::numbers::pi * v) / (std::numbers::pi * v);
        table_[i] = s * w;
    }
}

double SincInterpolator::kernel(double v) const {
    const double p = std::abs(v) * kPerCrossing;
    const int i = static_cast<int>(p);
    if (i + 1 >= static_cast<int>(table_.size())) return 0;
    const double f = p - i;
    return table_[i] + f * (table_[i + 1] - table_[i]);
}

double SincInterpolator::at(const double* x, long n, double u, double cutoff) const {
    const double c = std::min(1.0, cutoff);
    const double half = zc_ / c;  // kernel half-width in input samples
    const long k0 = static_cast<long>(std::ceil(u - half)), k1 = static_cast<long>(std::floor(u + half));
    double acc = 0, norm = 0;
    for (long k = k0; k <= k1; ++k) {
        const double h = kernel(c * (u - static_cast<double>(k)));
        norm += h;
        if (k >= 0 && k < n) acc += h * x[k];
    }
    return norm != 0 ? acc / norm : 0.0;  // unity gain at DC
}

std::vector<double> resample(const std::vector<double>& x, double fs_in_hz, double fs_out_hz, int zero_crossings) {
    if (fs_in_hz == fs_out_hz) return x;
    const SincInterpolator interp(zero_crossings);
    const double ratio = fs_in_hz / fs_out_hz;  // input samples per output sample
    const long n_out = std::lround(static_cast<double>(x.size()) / ratio);
    std::vector<double> y(std::max(0L, n_out));
    const double cutoff = std::min(1.0, fs_out_hz / fs_in_hz);
    for (long i = 0; i < n_out; ++i)
        y[i] = interp.at(x.data(), static_cast<long>(x.size()), static_cast<double>(i) * ratio, cutoff);
    return y;
}

}  // namespace glossa::acoustics
