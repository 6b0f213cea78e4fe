// The Kelly–Lochbaum waveguide against the transfer function (same physics), and its behaviour
// with moving and closing tracts.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"

using namespace glossa::acoustics;
using glossa::test::impulseSettings;
using glossa::test::spectralPeak;
using glossa::test::twoTube;

namespace {

struct Shape {
    const char* name;
    AreaFunction af;
};

std::vector<Shape> shapes() {
    AreaFunction t169 = AreaFunction::uniform(40, 0.169 / 40, 3e-4);  // not a multiple of Δz
    return {{"uniform 17.46", AreaFunction::uniform(44, 0.00396825, 3e-4)},
            {"two-tube /a/", twoTube(1, 9, 7, 8)},
            {"two-tube /i/", twoTube(8, 9, 1, 6)},
            {"uniform 16.9", t169}};
}

// The spectral peaks of the waveguide's impulse response (duration_s long) lie within `tolerance`
// of the transfer function's first `formants` poles, searched within ±`window` of each.
void expectImpulsePeaksAtPoles(const TractAcoustics& ac, double duration_s, int formants, double window,
                               double tolerance) {
    for (const auto& s : shapes()) {
        const Waveform ir =
            renderSound({{0.0}, {s.af}}, SourceControls::constant(100), 0, duration_s, impulseSettings(ac));
        const auto fm = areaFunctionFormants(s.af, ac);
        for (int k = 0; k < formants; ++k) {
            const double f = fm[k].frequency_hz;
            EXPECT_NEAR(spectralPeak(ir, (1 - window) * f, (1 + window) * f), f, tolerance * f)
                << s.name << " F" << k + 1;
        }
    }
}

// Criterion: a lossless waveguide's impulse response peaks within 1 % of the lossless poles.
TEST(Waveguide, LosslessImpulseResponsePeaksMatchTransferFunction) {
    expectImpulsePeaksAtPoles(TractAcoustics::lossless(), 1.0, 4, 0.05, 0.01);
}

// With every loss on, the two models still agree (walls, radiation, glottal resistance).
TEST(Waveguide, LossyImpulseResponsePeaksMatchTransferFunction) {
    expectImpulsePeaksAtPoles(TractAcoustics{}, 0.5, 3, 0.1, 0.015);
}

double rms(const std::vector<double>& x, size_t a, size_t b) {
    double s = 0;
    for (size_t i = a; i < b; ++i) s += x[i] * x[i];
    return std::sqrt(s / static_cast<double>(b - a));
}

// A 1 s glide between /a/ and /i/ shapes has no click: its largest sample-to-sample step is
// no larger than in the static endpoints' sounds, and no sample is NaN.
TEST(Waveguide, GlideHasNoDiscontinuity) {
    const AreaFunction a = twoTube(1, 9, 7, 8), i = twoTube(8, 9, 1, 6);
    RenderSettings rs;
    rs.noise.frication = false;
    rs.voice.aspiration_flow_m3_s = 0;
    auto maxStep = [](const Waveform& w) {
        double m = 0;
        for (size_t k = 1; k < w.samples.size(); ++k) {
            EXPECT_TRUE(std::isfinite(w.samples[k]));
            m = std::max(m, std::abs(w.samples[k] - w.samples[k - 1]));
        }
        return m;
    };
    const Waveform glide = renderSound({{0.0, 1.0}, {a, i}}, SourceControls::constant(100), 0, 1.0, rs);
    const double ref = std::max(maxStep(renderSound({{0.0}, {a}}, SourceControls::constant(100), 0, 0.3, rs)),
                                maxStep(renderSound({{0.0}, {i}}, SourceControls::constant(100), 0, 0.3, rs)));
    EXPECT_LT(maxStep(glide), 1.2 * ref);
    // And the sound really moves: the strongest partial of the F1 region lies at /a/'s F1 in the
    // first 0.1 s and at /i/'s in the last, within one harmonic (100 Hz: the partial nearest F1
    // or, under the source's spectral tilt, its lower neighbour), and falls by most of the way.
    const double f1_a = areaFunctionFormants(a, rs.acoustics).at(0).frequency_hz;
    const double f1_i = areaFunctionFormants(i, rs.acoustics).at(0).frequency_hz;
    ASSERT_GT(f1_a - f1_i, 300);
    const size_t tenth = glide.samples.size() / 10;
    const Waveform first{glide.sample_rate_hz, {glide.samples.begin(), glide.samples.begin() + tenth}};
    const Waveform last{glide.sample_rate_hz, {glide.samples.end() - tenth, glide.samples.end()}};
    const double peak_first = spectralPeak(first, 150, 1100), peak_last = spectralPeak(last, 150, 1100);
    EXPECT_NEAR(peak_first, f1_a, 100);
    EXPECT_NEAR(peak_last, f1_i, 100);
    EXPECT_GT(peak_first - peak_last, 0.7 * (f1_a - f1_i));
}

// An occluded tract is near-silent and stays finite; opening it gives a burst.
TEST(Waveguide, OcclusionIsSilentAndReleaseBursts) {
    AreaFunction open = AreaFunction::uniform(44, 0.00396825, 3e-4), closed = open;
    closed.area_m2[30] = 0;
    RenderSettings rs;
    const Waveform w_open = renderSound({{0.0}, {open}}, SourceControls::constant(100), 0, 0.5, rs);
    const Waveform w_closed = renderSound({{0.0}, {closed}}, SourceControls::constant(100), 0, 0.5, rs);
    for (double x : w_closed.samples) ASSERT_TRUE(std::isfinite(x));
    const size_t n = w_open.samples.size();
    EXPECT_LT(rms(w_closed.samples, n / 2, n), 1e-3 * rms(w_open.samples, n / 2, n));  // < −60 dB

    // Voiceless closure 0–0.3 s, released over 10 ms: the burst is the only sound source.
    const AreaFunctionSequence stop{{0.0, 0.3, 0.31, 0.6}, {closed, closed, open, open}};
    const SourceControls voiceless = SourceControls::constant(100, 0.0, 0.0);
    const Waveform burst = renderSound(stop, voiceless, 0, 0.6, rs);
    RenderSettings no_burst = rs;
    no_burst.noise.bursts = false;
    const Waveform quiet = renderSound(stop, voiceless, 0, 0.6, no_burst);
    const size_t r = static_cast<size_t>(0.30 * burst.sample_rate_hz),
                 e = static_cast<size_t>(0.34 * burst.sample_rate_hz);
    EXPECT_GT(rms(burst.samples, r, e), 1e3 * (rms(burst.samples, r / 2, r - 100) + 1e-12));
    EXPECT_GT(rms(burst.samples, r, e), 100 * (rms(quiet.samples, r, e) + 1e-12));
}

// Same inputs, same seed: bit-identical sound; another seed: different noise.
TEST(Waveguide, RendersAreDeterministic) {
    const AreaFunction af = twoTube(1, 9, 7, 8);
    RenderSettings rs;
    const Waveform a = renderSound({{0.0}, {af}}, SourceControls::constant(100), 0, 0.2, rs);
    const Waveform b = renderSound({{0.0}, {af}}, SourceControls::constant(100), 0, 0.2, rs);
    EXPECT_EQ(a.samples, b.samples);
    rs.noise.seed = 7;
    EXPECT_NE(a.samples, renderSound({{0.0}, {af}}, SourceControls::constant(100), 0, 0.2, rs).samples);
}

// The output lasts what was asked, at the rate asked, for tract lengths on and off the Δz grid.
TEST(Waveguide, DurationAndRateAreExact) {
    for (double fs : {16000.0, 44100.0, 48000.0})
        for (const auto& s : shapes()) {
            RenderSettings rs;
            rs.sample_rate_hz = fs;
            const Waveform w = renderSound({{0.0}, {s.af}}, SourceControls::constant(100), 0, 0.25, rs);
            EXPECT_EQ(w.samples.size(), static_cast<size_t>(std::lround(0.25 * fs))) << s.name << " " << fs;
            EXPECT_EQ(w.sample_rate_hz, fs);
        }
}

}  // namespace
