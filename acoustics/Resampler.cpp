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

PolyphaseInterpolator::PolyphaseInterpolator(double cutoff, int zero_crossings, int phases) : phases_(phases) {
    const double c = std::min(1.0, cutoff);
    const SincInterpolator kernel_source(zero_crossings);
    half_ = static_cast<int>(std::ceil(zero_crossings / c));
    taps_ = 2 * half_ + 1;
    table_.resize(static_cast<size_t>(phases_ + 1) * taps_);
    std::vector<double> row(taps_);
    for (int p = 0; p <= phases_; ++p) {
        // Tap t multiplies x[k0 − half + t]; its distance from the read position u = k0 + p/P.
        double sum = 0;
        for (int t = 0; t < taps_; ++t) {
            const double d = static_cast<double>(p) / phases_ + half_ - t;
            row[t] = kernel_source.kernel(c * d);
            sum += row[t];
        }
        for (int t = 0; t < taps_; ++t) table_[static_cast<size_t>(p) * taps_ + t] = row[t] / sum;
    }
}

double PolyphaseInterpolator::at(const double* x, long n, double u) const {
    const long k0 = static_cast<long>(std::floor(u));
    const int p = static_cast<int>(std::lround((u - static_cast<double>(k0)) * phases_));
    const double* h = &table_[static_cast<size_t>(p) * taps_];
    const long first = k0 - half_;
    double acc = 0;
    if (first >= 0 && first + taps_ <= n) {
        const double* xs = x + first;
        double s[4] = {0, 0, 0, 0};  // fixed-order partial sums: pipelined and deterministic
        int t = 0;
        for (; t + 4 <= taps_; t += 4)
            for (int q = 0; q < 4; ++q) s[q] += h[t + q] * xs[t + q];
        for (; t < taps_; ++t) s[0] += h[t] * xs[t];
        acc = (s[0] + s[1]) + (s[2] + s[3]);
    } else {
        for (int t = 0; t < taps_; ++t) {
            const long k = first + t;
            if (k >= 0 && k < n) acc += h[t] * x[k];
        }
    }
    return acc;
}

std::vector<double> resample(const std::vector<double>& x, double fs_in_hz, double fs_out_hz, int zero_crossings) {
    if (fs_in_hz == fs_out_hz) return x;
    const double ratio = fs_in_hz / fs_out_hz;  // input samples per output sample
    const long n_out = std::lround(static_cast<double>(x.size()) / ratio);
    std::vector<double> y(std::max(0L, n_out));
    const PolyphaseInterpolator interp(std::min(1.0, fs_out_hz / fs_in_hz), zero_crossings);
    for (long i = 0; i < n_out; ++i)
        y[i] = interp.at(x.data(), static_cast<long>(x.size()), static_cast<double>(i) * ratio);
    return y;
}

}  // namespace glossa::acoustics
