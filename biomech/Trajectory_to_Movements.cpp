// Kinematic measures of a flesh-point track: zero-phase low-pass, tangential speed, movements
// cut at speed minima, onset/offset at 10 % of the peak, and the per-movement measures.
#include "glossa/biomech/Trajectory_to_Movements.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace glossa::biomech {
namespace {

// y[i] = b0 x[i] + b1 x[i−1] + b2 x[i−2] − a1 y[i−1] − a2 y[i−2] (transposed direct form II).
struct Biquad {
    double b0, b1, b2, a1, a2;
};

// 2nd-order Butterworth low-pass by the bilinear transform with the cut-off pre-warped, so that
// the digital filter is −3 dB exactly at cutoff_hz (Oppenheim & Schafer 2010, §7.2).
Biquad butterworthLowpass(double sample_rate_hz, double cutoff_hz) {
    const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
    const double norm = 1 / (1 + std::numbers::sqrt2 * k + k * k);
    const double b0 = k * k * norm;
    return {b0, 2 * b0, b0, 2 * (k * k - 1) * norm, (1 - std::numbers::sqrt2 * k + k * k) * norm};
}

// Runs the filter over x in place, its state set to the steady state of a constant x[0] (the
// DC gain is 1), so a signal that starts away from zero causes no start-up transient.
void filterInPlace(const Biquad& f, std::vector<double>& x) {
    if (x.empty()) return;
    double z2 = (f.b2 - f.a2) * x[0];
    double z1 = (f.b1 - f.a1) * x[0] + z2;
    for (double& v : x) {
        const double in = v, out = f.b0 * in + z1;
        z1 = f.b1 * in - f.a1 * out + z2;
        z2 = f.b2 * in - f.a2 * out;
        v = out;
    }
}

// Position at a fractional sample index, linear between samples.
double at(const std::vector<double>& v, double index) {
    const size_t i = std::min(static_cast<size_t>(index), v.size() - 2);
    return v[i] + (index - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

// Local maxima of s (interior samples; a plateau counts once, at its first sample, when the
// speed falls after it).
std::vector<size_t> localMaxima(const std::vector<double>& s) {
    std::vector<size_t> peaks;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
        if (!(s[i] > s[i - 1])) continue;
        size_t j = i;
        while (j + 1 < s.size() && s[j + 1] == s[i]) ++j;
        if (j + 1 < s.size() && s[j + 1] < s[i]) peaks.push_back(i);
        i = j;
    }
    return peaks;
}

// Topographic prominence of the peak at k within [lo, hi]: its height above the higher of the
// lowest speeds reached on each side before a strictly higher sample or the window's edge.
double prominence(const std::vector<double>& s, size_t k, size_t lo, size_t hi) {
    double left = s[k], right = s[k];
    for (size_t j = k; j > lo && s[j - 1] <= s[k]; --j) left = std::min(left, s[j - 1]);
    for (size_t j = k; j < hi && s[j + 1] <= s[k]; ++j) right = std::min(right, s[j + 1]);
    return s[k] - std::max(left, right);
}

// A movement as fractional sample indices of its onset and offset, and its top sample.
struct Span {
    double on, off;
    size_t top;
};

// The segmentation, top-down so that every cut agrees with the onset/offset rule. In a region
// of the track, the highest speed peak P owns the samples around it where the speed stays at or
// above fraction·P; onset and offset are the crossings of fraction·P, interpolated. A speed
// minimum is thus a boundary exactly when it falls below the threshold of the larger of the two
// movements it separates, and every dip inside a movement stays above its threshold (testing two
// neighbouring peaks alone could keep, inside one movement, a dip below 10 % of the movement's
// peak). The regions left and right of P are segmented in turn; where one of their movements
// never falls to its own threshold before P's (abutting movements), it ends at the lowest speed
// between its outermost peak and P. A movement that reaches the start or end of the track
// without a crossing has no onset or offset and is dropped.
struct Segmenter {
    const std::vector<double>& s;
    const std::vector<size_t>& peaks;  // local maxima, increasing
    double fraction;
    double floor_m_s;  // a region whose highest peak is lower holds no reported movement
    std::vector<Span> spans;

    double lowestBetween(size_t a, size_t b) const {  // a ≤ b: the index of the lowest sample
        return static_cast<double>(
            std::min_element(s.begin() + static_cast<long>(a), s.begin() + static_cast<long>(b) + 1) - s.begin());
    }

    void split(size_t lo, size_t hi) {  // the samples lo..hi, inclusive
        const auto first = std::lower_bound(peaks.begin(), peaks.end(), lo),
                   last = std::upper_bound(peaks.begin(), peaks.end(), hi);
        if (first >= last) return;
        const size_t top = *std::max_element(first, last, [&](size_t a, size_t b) { return s[a] < s[b]; });
        if (s[top] < floor_m_s) return;
        const double threshold = fraction * s[top];
        size_t i = top, j = top;
        while (i > lo && s[i - 1] >= threshold) --i;
        while (j < hi && s[j + 1] >= threshold) ++j;
        const bool left_open = i == lo && s[lo] >= threshold, right_open = j == hi && s[hi] >= threshold;
        const double on = left_open ? lowestBetween(lo, *first)
                                    : static_cast<double>(i - 1) + (threshold - s[i - 1]) / (s[i] - s[i - 1]);
        const double off = right_open ? lowestBetween(*(last - 1), hi)
                                      : static_cast<double>(j + 1) - (threshold - s[j + 1]) / (s[j] - s[j + 1]);
        if (!(left_open && lo == 0) && !(right_open && hi == s.size() - 1)) spans.push_back({on, off, top});
        if (!left_open) split(lo, i - 1);
        if (!right_open) split(j + 1, hi);
    }
};

// The measures of one movement.
Movement measure(const Span& sp, const std::vector<double>& s, const std::vector<size_t>& peaks,
                 const std::vector<double>& x, const std::vector<double>& y, double t0_s, double dt_s,
                 const MovementSettings& set) {
    Movement mv;
    const size_t top = sp.top;
    // Peak by the parabola through the top sample and its neighbours (sub-sample time and height).
    const double sl = s[top - 1], sc = s[top], sr = s[top + 1], curve = sl - 2 * sc + sr;
    const double shift = curve < 0 ? std::clamp(0.5 * (sl - sr) / curve, -0.5, 0.5) : 0.0;
    mv.start_s = t0_s + sp.on * dt_s;
    mv.end_s = t0_s + sp.off * dt_s;
    mv.peak_time_s = t0_s + (static_cast<double>(top) + shift) * dt_s;
    mv.peak_speed_m_s = sc - 0.25 * (sl - sr) * shift;
    mv.amplitude_m = std::hypot(at(x, sp.off) - at(x, sp.on), at(y, sp.off) - at(y, sp.on));
    const size_t lo = static_cast<size_t>(std::floor(sp.on)), hi = static_cast<size_t>(std::ceil(sp.off));
    mv.speed_peaks = 0;
    for (auto k = std::upper_bound(peaks.begin(), peaks.end(), lo); k != peaks.end() && *k < hi; ++k)
        if (*k == top || prominence(s, *k, lo, hi) >= set.peak_prominence_fraction * s[top]) ++mv.speed_peaks;
    return mv;
}

}  // namespace

std::vector<double> lowpassZeroPhase(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz) {
    if (!(cutoff_hz > 0 && cutoff_hz < 0.5 * sample_rate_hz))
        throw std::invalid_argument("the low-pass cut-off must lie between 0 and half the sample rate");
    const size_t n = x.size();
    if (n < 2) return x;
    // Odd reflection about each end (as MATLAB's and SciPy's filtfilt): the padded signal
    // continues the track's slope, so the forward and backward transients fall in the padding.
    // Three time constants of the filter, 3·fs/fc samples, let them decay.
    const size_t pad = std::min(n - 1, static_cast<size_t>(std::ceil(3 * sample_rate_hz / cutoff_hz)));
    std::vector<double> v;
    v.reserve(n + 2 * pad);
    for (size_t k = pad; k >= 1; --k) v.push_back(2 * x[0] - x[k]);
    v.insert(v.end(), x.begin(), x.end());
    for (size_t k = 1; k <= pad; ++k) v.push_back(2 * x[n - 1] - x[n - 1 - k]);
    const Biquad f = butterworthLowpass(sample_rate_hz, cutoff_hz);
    filterInPlace(f, v);
    std::reverse(v.begin(), v.end());
    filterInPlace(f, v);
    std::reverse(v.begin(), v.end());
    return {v.begin() + static_cast<long>(pad), v.begin() + static_cast<long>(pad + n)};
}

std::vector<double> tangentialSpeed(const std::vector<double>& x_m, const std::vector<double>& y_m, double dt_s) {
    const size_t n = x_m.size();
    if (n < 3 || y_m.size() != n) throw std::invalid_argument("tangentialSpeed needs two tracks of at least 3 samples");
    auto derivative = [&](const std::vector<double>& p, size_t i) {
        if (i == 0) return (-3 * p[0] + 4 * p[1] - p[2]) / (2 * dt_s);
        if (i == n - 1) return (3 * p[n - 1] - 4 * p[n - 2] + p[n - 3]) / (2 * dt_s);
        return (p[i + 1] - p[i - 1]) / (2 * dt_s);
    };
    std::vector<double> s(n);
    for (size_t i = 0; i < n; ++i) s[i] = std::hypot(derivative(x_m, i), derivative(y_m, i));
    return s;
}

std::vector<Movement> findMovements(double t0_s, double dt_s, const std::vector<double>& x_m,
                                    const std::vector<double>& y_m, const MovementSettings& settings) {
    const bool filter = settings.lowpass_hz > 0;
    const std::vector<double> x = filter ? lowpassZeroPhase(x_m, 1 / dt_s, settings.lowpass_hz) : x_m;
    const std::vector<double> y = filter ? lowpassZeroPhase(y_m, 1 / dt_s, settings.lowpass_hz) : y_m;
    const std::vector<double> s = tangentialSpeed(x, y, dt_s);
    const std::vector<size_t> peaks = localMaxima(s);
    Segmenter seg{s, peaks, settings.threshold_fraction, settings.min_peak_speed_m_s, {}};
    seg.split(0, s.size() - 1);
    std::sort(seg.spans.begin(), seg.spans.end(), [](const Span& a, const Span& b) { return a.on < b.on; });
    std::vector<Movement> movements;
    for (const Span& sp : seg.spans) {
        const Movement mv = measure(sp, s, peaks, x, y, t0_s, dt_s, settings);
        if (mv.peak_speed_m_s >= settings.min_peak_speed_m_s && mv.amplitude_m > 0) movements.push_back(mv);
    }
    return movements;
}

}  // namespace glossa::biomech
