// The nasal branch in the time domain: energy conservation at the three-port junction, the
// waveguide's impulse response against the branched transfer function's poles and zeros, a
// closed port rendering bit for bit what the unbranched tract renders, and the murmur of a
// voiced nasal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "TestSupport.h"
#include "glossa/acoustics/AreaFunctionSequence_to_Sound.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"
#include "glossa/acoustics/KellyLochbaumTract.h"

using namespace glossa::acoustics;
using glossa::test::impulseSettings;
using glossa::test::spectralPeak;

namespace {

// Lossless, ideal ends, no source after the first sample: Σ Y·(f² + b²) over the oral and nasal
// sections is invariant from tick to tick only if the port's adaptor conserves energy (its
// weights 2·Y_i/ΣY over all three sections) and every wave is scattered exactly once per tick
// (the nose's junctions at the right parities).
TEST(NasalWaveguide, PortJunctionConservesEnergy) {
    const TractAcoustics ac = TractAcoustics::lossless();
    for (int port_junction : {17, 18}) {  // both parities
        KellyLochbaumTract t(40, ac, 29, port_junction);
        std::vector<double> oral(40), nose(29);
        for (int k = 0; k < 40; ++k) oral[k] = (1.0 + 4.0 * std::sin(0.2 * k) * std::sin(0.2 * k)) * 1e-4;
        for (int i = 0; i < 29; ++i) nose[i] = (0.7 + 0.1 * i) * 1e-4;
        nose[0] = 0.4e-4;  // the port
        t.setShape(oral.data(), 0.004, 0, nose.data());
        t.tick(1e-4);
        const double e0 = t.waveEnergy();
        ASSERT_GT(e0, 0);
        double worst = 0;
        for (int s = 0; s < 20000; ++s) {
            t.tick(0.0);
            worst = std::max(worst, std::abs(t.waveEnergy() / e0 - 1));
        }
        EXPECT_LT(worst, 1e-11) << "port at junction " << port_junction;
    }
}

AreaFunction withPort(AreaFunction af, double port_cm2, double at_cm) {
    af.nasal_port_area_m2 = port_cm2 * 1e-4;
    af.nasal_port_position_m = at_cm * 1e-2;
    return af;
}

struct Shape {
    const char* name;
    AreaFunction af;
};

// A nasalised neutral vowel, and the same tube closed at the lips (/m/-like); the shipped nose.
std::vector<Shape> branchedShapes() {
    const AreaFunction open = AreaFunction::uniform(70, 0.175 / 70, 3e-4);
    AreaFunction closed = open;
    closed.area_m2[68] = closed.area_m2[69] = 0;
    return {{"nasalised neutral", withPort(open, 0.5, 9)}, {"lips closed", withPort(closed, 0.5, 9)}};
}

// |DFT| of a whole (decayed) impulse response, unwindowed: the response's own spectrum (a window
// would weight its decay, not its start, and exaggerate every narrow resonance).
double spectrumAt(const Waveform& w, double f_hz) {
    std::complex<double> s = 0;
    const double step = 2 * std::numbers::pi * f_hz / w.sample_rate_hz;
    for (size_t k = 0; k < w.samples.size(); ++k) s += w.samples[k] * std::polar(1.0, -step * static_cast<double>(k));
    return std::abs(s);
}

// The spectral peaks of the branched waveguide's impulse response lie within `tolerance` of the
// transfer function's poles.
void expectImpulsePeaksAtPoles(const TractAcoustics& ac, double duration_s, double tolerance) {
    for (const auto& s : branchedShapes()) {
        const Waveform ir =
            renderSound({{0.0}, {s.af}}, SourceControls::constant(100), 0, duration_s, impulseSettings(ac));
        FormantSearch search;
        search.max_hz = 3500;
        search.max_formants = 8;
        const auto poles = areaFunctionFormants(s.af, ac, search);
        ASSERT_GE(poles.size(), 4u) << s.name;
        for (const Formant& p : poles)
            EXPECT_NEAR(spectralPeak(ir, 0.97 * p.frequency_hz, 1.03 * p.frequency_hz), p.frequency_hz,
                        tolerance * p.frequency_hz)
                << s.name << " pole " << p.frequency_hz;
    }
}

TEST(NasalWaveguide, LosslessImpulseResponsePeaksAtPoles) {
    expectImpulsePeaksAtPoles(TractAcoustics::lossless(), 1.0, 0.01);
}

TEST(NasalWaveguide, LossyImpulseResponsePeaksAtPoles) { expectImpulsePeaksAtPoles(TractAcoustics{}, 0.5, 0.015); }

// With every loss on (and with the nose's walls rigid), the waveguide's spectrum is the exact
// radiated spectrum |jω·H(jω)| (up to a
// constant): its median deviation over 100–3500 Hz is within 1 dB, and near each zero its
// minimum lies within 1.5 % of the exact spectrum's (a pole beside a zero moves the minimum off
// the zero in both alike).
TEST(NasalWaveguide, LossySpectrumIsTheTransferFunctions) {
    TractAcoustics rigid_nose;
    rigid_nose.nasal.yielding_walls = false;
    for (const TractAcoustics& ac : {TractAcoustics{}, rigid_nose})
        for (const auto& s : branchedShapes()) {
            const Waveform ir =
                renderSound({{0.0}, {s.af}}, SourceControls::constant(100), 0, 0.5, impulseSettings(ac));
            std::vector<double> f;
            for (double x = 100; x <= 3500; x += 10) f.push_back(x);
            const std::vector<double> exact = transferMagnitude_db(s.af, ac, f);
            std::vector<double> wg(f.size()), diff(f.size());
            for (size_t i = 0; i < f.size(); ++i) {
                wg[i] = 20 * std::log10(spectrumAt(ir, f[i]));
                diff[i] = wg[i] - exact[i] - 20 * std::log10(f[i]);
            }
            std::vector<double> sorted = diff;
            std::sort(sorted.begin(), sorted.end());
            const double offset = sorted[sorted.size() / 2];
            for (double& d : diff) d = std::abs(d - offset);
            std::sort(diff.begin(), diff.end());
            std::printf("%s: |waveguide − exact| median %.2f dB, 90th percentile %.2f dB\n", s.name,
                        diff[diff.size() / 2], diff[diff.size() * 9 / 10]);
            EXPECT_LT(diff[diff.size() / 2], 1.0) << s.name;
            FormantSearch search;
            search.max_hz = 3500;
            for (const Formant& z : areaFunctionZeros(s.af, ac, search)) {
                size_t e = 0, w = 0;
                double e_low = 1e300, w_low = 1e300;
                for (size_t i = 0; i < f.size(); ++i) {
                    if (std::abs(f[i] - z.frequency_hz) > 0.1 * z.frequency_hz) continue;
                    if (exact[i] + 20 * std::log10(f[i]) < e_low) e_low = exact[e = i] + 20 * std::log10(f[i]);
                    if (wg[i] < w_low) w_low = wg[w = i];
                }
                EXPECT_NEAR(f[w], f[e], 0.015 * f[e]) << s.name << " zero " << z.frequency_hz;
            }
        }
}

// A closed port renders exactly what the unbranched tract renders; a port that opens later
// changes nothing before it starts to open.
TEST(NasalWaveguide, ClosedPortRendersBitForBit) {
    RenderSettings rs;
    const AreaFunction a = glossa::test::twoTube(1, 9, 7, 8);
    const AreaFunction a_closed = withPort(a, 0, 9);
    const SourceControls voice = SourceControls::constant(100);
    const std::vector<double> times = {0.0, 0.2, 0.25, 0.4};
    const Waveform oral = renderSound({times, {a, a, a, a}}, voice, 0, 0.4, rs);
    EXPECT_EQ(renderSound({times, {a_closed, a_closed, a_closed, a_closed}}, voice, 0, 0.4, rs).samples, oral.samples);
    const Waveform opening =
        renderSound({times, {a_closed, a_closed, withPort(a, 0.5, 9), withPort(a, 0.5, 9)}}, voice, 0, 0.4, rs);
    const size_t before = static_cast<size_t>(0.199 * rs.sample_rate_hz);
    const std::vector<double> head(oral.samples.begin(), oral.samples.begin() + static_cast<long>(before));
    EXPECT_EQ(std::vector<double>(opening.samples.begin(), opening.samples.begin() + static_cast<long>(before)), head);
    EXPECT_NE(opening.samples, oral.samples);  // and the port does open
}

double rms(const std::vector<double>& x, size_t a, size_t b) {
    double s = 0;
    for (size_t i = a; i < b; ++i) s += x[i] * x[i];
    return std::sqrt(s / static_cast<double>(b - a));
}

// Voicing through a nasal: with the lips closed and the port open the voice goes on (the outlet
// is the nose: no choked glottis, no burst at the release) and radiates from the nostrils; the
// same closure with the port shut is silent but for the voice bar.
TEST(NasalWaveguide, VoicedNasalMurmurRadiatesThroughTheNose) {
    RenderSettings rs;
    rs.noise.frication = false;
    rs.voice.aspiration_flow_m3_s = 0;
    const SourceControls voice = SourceControls::constant(100);
    const AreaFunction vowel = AreaFunction::uniform(70, 0.175 / 70, 3e-4);
    const AreaFunction m = branchedShapes()[1].af;
    AreaFunction b = m;
    b.nasal_port_area_m2 = 0;
    const Waveform wv = renderSound({{0.0}, {vowel}}, voice, 0, 0.5, rs);
    const Waveform wm = renderSound({{0.0}, {m}}, voice, 0, 0.5, rs);
    const Waveform wb = renderSound({{0.0}, {b}}, voice, 0, 0.5, rs);
    const size_t n = wv.samples.size();
    const double lv = rms(wv.samples, n / 2, n), lm = rms(wm.samples, n / 2, n), lb = rms(wb.samples, n / 2, n);
    std::printf("murmur re vowel %.1f dB, closed port re vowel %.1f dB\n", 20 * std::log10(lm / lv),
                20 * std::log10(lb / lv));
    EXPECT_GT(lm, 0.01 * lv);  // within 40 dB of the vowel
    EXPECT_GT(lm, 30 * lb);    // and far above the closed tract
}

}  // namespace
