#include "glossa/acoustics/Sound_to_Formant.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "glossa/acoustics/GaussianWindow.h"
#include "glossa/acoustics/LPC.h"
#include "glossa/acoustics/Resampler.h"

namespace glossa::acoustics {

void FormantAnalysis::validate() const {
    if (!(ceiling_hz >= 500 && ceiling_hz <= 50000))
        throw std::invalid_argument("ceiling must be within 500..50000 Hz");
    if (!(step_s >= 0 && step_s <= 1)) throw std::invalid_argument("time step must be within 0..1 s");
    if (!(window_s >= 0.001 && window_s <= 1)) throw std::invalid_argument("window must be within 0.001..1 s");
    if (!(formants >= 1 && formants <= 20)) throw std::invalid_argument("number of formants must be within 1..20");
    if (!(preemphasis_hz >= 0)) throw std::invalid_argument("pre-emphasis frequency must be >= 0 Hz");
}

namespace {

constexpr double kPi = std::numbers::pi;

// A sound on Praat's time grid: sample i (0-based) at x1 + i·dx.
struct GridSound {
    std::vector<double> s;
    double dx, x1;
};

// Half-width of the analysis resampler's windowed sinc. 8 zero crossings keep the pass band
// flat to ≈ 0.85 of the new Nyquist frequency (F1–F4 of a 5 kHz analysis), at two thirds of the
// cost of the 12 used for audio.
constexpr int kAnalysisZeroCrossings = 8;

// Step 1: resample to 2·ceiling with Praat's time alignment (the new samples centred in the
// same time domain [0, T]); Praat copies the sound when the rate already matches.
GridSound resampleForAnalysis(const Waveform& w, double ceiling_hz) {
    const double fs = w.sample_rate_hz, fs2 = 2 * ceiling_hz, T = w.samples.size() / fs;
    if (std::abs(fs2 / fs - 1) < 1e-6) return {w.samples, 1 / fs, 0.5 / fs};
    const long nx = std::lround(T * fs2);
    GridSound g{std::vector<double>(std::max(0L, nx)), 1 / fs2, 0.5 * (T - (nx - 1) / fs2)};
    const PolyphaseInterpolator interp(std::min(1.0, fs2 / fs), kAnalysisZeroCrossings);
    const long n = static_cast<long>(w.samples.size());
    for (long i = 0; i < nx; ++i) {
        const double t = g.x1 + i * g.dx;
        g.s[i] = interp.at(w.samples.data(), n, t * fs - 0.5);  // input sample k sits at (k + ½)/fs
    }
    return g;
}

// Step 5: formants from the roots of the LPC polynomial.
std::vector<Formant> formantsFromLpc(const std::vector<double>& a, double nyquist_hz,
                                     std::vector<std::complex<double>>& roots) {
    std::vector<Formant> out;
    constexpr double kSafetyMargin_hz = 50;
    lpcRoots(a, roots);
    for (const auto& z : roots) {
        if (z.imag() < 0) continue;
        const double f = std::abs(std::atan2(z.imag(), z.real())) * nyquist_hz / kPi;
        if (f < kSafetyMargin_hz || f > nyquist_hz - kSafetyMargin_hz) continue;
        out.push_back({f, -std::log(std::norm(z)) * nyquist_hz / kPi});
    }
    std::sort(out.begin(), out.end(),
              [](const Formant& p, const Formant& q) { return p.frequency_hz < q.frequency_hz; });
    return out;
}

}  // namespace

FormantTrack soundToFormants(const Waveform& sound, const FormantAnalysis& an,
                             const std::function<void(double)>& progress) {
    an.validate();
    if (sound.samples.empty()) throw std::invalid_argument("the sound has no samples");
    GridSound g = resampleForAnalysis(sound, an.ceiling_hz);
    // Prefix sums of the squared samples before pre-emphasis, for each frame's intensity.
    std::vector<double> energy(g.s.size() + 1, 0.0);
    for (size_t i = 0; i < g.s.size(); ++i) energy[i + 1] = energy[i] + g.s[i] * g.s[i];
    // Step 2: pre-emphasis, backwards in place.
    const double pre = std::exp(-2 * kPi * an.preemphasis_hz * g.dx);
    // (i-- > 1: a sound resampled to fewer than 2 samples has nothing to filter, and is refused below.)
    for (size_t i = g.s.size(); i-- > 1;) g.s[i] -= pre * g.s[i - 1];

    // Step 3: frame layout exactly as Praat's.
    const long nx = static_cast<long>(g.s.size());
    const int poles = static_cast<int>(2 * an.formants);
    const double dt = an.step_s > 0 ? an.step_s : an.window_s / 4, duration = nx * g.dx;
    double dt_window = 2 * an.window_s;
    long n_frames = 1 + static_cast<long>(std::floor((duration - dt_window) / dt));
    long nsamp = static_cast<long>(std::floor(dt_window / g.dx));
    const long half = nsamp / 2;
    double t1 = g.x1 + 0.5 * (duration - g.dx - (n_frames - 1) * dt);
    if (n_frames < 1) {  // shorter than one window: one frame over the whole sound
        n_frames = 1;
        t1 = g.x1 + 0.5 * duration;
        nsamp = nx;
    }
    if (std::min(nsamp, nx) < poles + 1)
        throw std::invalid_argument("the sound is too short for the analysis (" + std::to_string(nx) + " samples at " +
                                    std::to_string(static_cast<int>(1 / g.dx)) + " Hz)");
    const std::vector<double> window = gaussianWindow(nsamp);

    FormantTrack track;
    track.xmin_s = 0;
    track.xmax_s = sound.samples.size() / sound.sample_rate_hz;
    track.dx_s = dt;
    track.x1_s = t1;
    track.max_formants = (poles + 1) / 2;
    track.frames.resize(n_frames);
    std::vector<double> frame(nsamp), a;
    BurgWorkspace work;
    std::vector<std::complex<double>> roots;
    for (long f = 0; f < n_frames; ++f) {
        if (progress && f % 100 == 0) progress(static_cast<double>(f) / n_frames);
        FormantFrame& fr = track.frames[f];
        fr.time_s = t1 + f * dt;
        const long left = static_cast<long>(std::floor((fr.time_s - g.x1) / g.dx));  // 0-based low index
        const long start = std::max(0L, left + 1 - half), end = std::min(nx - 1, left + half);
        double peak = 0;
        for (long i = start; i <= end; ++i) peak = std::max(peak, g.s[i] * g.s[i]);
        const double ms = std::max(0.0, energy[end + 1] - energy[start]) / std::max(1L, end - start + 1);
        fr.praat_intensity = peak;
        fr.intensity_db = ms > 0 ? 10 * std::log10(ms / 4e-10) : -INFINITY;
        if (peak == 0) continue;  // Burg cannot take all zeros
        const long len = end - start + 1;
        for (long j = 0; j < len; ++j) frame[j] = g.s[start + j] * window[j];
        if (burg(frame.data(), static_cast<int>(len), poles, a, work))
            fr.formants = formantsFromLpc(a, 0.5 / g.dx, roots);
        if (static_cast<int>(fr.formants.size()) > track.max_formants) fr.formants.resize(track.max_formants);
    }
    return track;
}

}  // namespace glossa::acoustics
