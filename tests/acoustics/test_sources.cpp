// Glottal source, noise generator, resampler and voicing behind an occlusion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "glossa/acoustics/ClosedTractVoicing.h"
#include "glossa/acoustics/LFSource.h"
#include "glossa/acoustics/Noise.h"
#include "glossa/acoustics/Resampler.h"

using namespace glossa::acoustics;

namespace {

// The LF flow starts and ends at zero (zero net derivative), never goes negative, peaks at 1,
// and its closed-form derivative is the finite difference of its closed-form flow.
TEST(LFSource, FlowPulseIsConsistentForAllRd) {
    for (double rd : {0.3, 0.45, 1.0, 1.5, 2.5}) {
        const LFPulse p(rd);
        double peak = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double ph = i / 2000.0;
            EXPECT_GE(p.exactFlow(ph), 0.0) << rd;
            peak = std::max(peak, p.exactFlow(ph));
            EXPECT_NEAR(p.flow(ph), p.exactFlow(ph), 2e-5);
        }
        EXPECT_NEAR(peak, 1.0, 1e-3) << rd;
        EXPECT_NEAR(p.exactFlow(0.999999), 0.0, 1e-4) << rd;
        for (double ph : {0.1, 0.3, 0.5, 0.8, 0.95}) {
            const double h = 1e-6;
            const double fd = (p.exactFlow(ph + h) - p.exactFlow(ph - h)) / (2 * h);
            EXPECT_NEAR(p.derivative(ph), fd, 1e-4 * std::max(1.0, std::abs(fd))) << rd << " @" << ph;
        }
    }
    EXPECT_THROW(LFPulse(0.1), std::invalid_argument);
}

TEST(GlottalPhase, CountsPeriods) {
    GlottalPhase g;
    int periods = 0;
    for (int i = 0; i < 44100; ++i) periods += g.advance(100, 1 / 44100.0);
    EXPECT_EQ(periods, 100);
}

TEST(Noise, IsDeterministicAndGaussian) {
    Noise a(42), b(42), c(43);
    double s = 0, s2 = 0;
    const int n = 200000;
    bool differs = false;
    for (int i = 0; i < n; ++i) {
        const double x = a.gaussian();
        EXPECT_EQ(x, b.gaussian());
        differs |= (x != c.gaussian());
        s += x;
        s2 += x * x;
    }
    EXPECT_TRUE(differs);
    EXPECT_NEAR(s / n, 0.0, 0.01);
    EXPECT_NEAR(s2 / n, 1.0, 0.01);
}

// A sine below both Nyquist frequencies survives resampling (amplitude and phase); one above
// the output Nyquist frequency is removed.
TEST(Resampler, KeepsInBandSinesAndRejectsAliases) {
    const double fs_in = 44100, fs_out = 10000;
    std::vector<double> x(44100), y(44100);
    for (size_t i = 0; i < x.size(); ++i) {
        x[i] = std::sin(2 * std::numbers::pi * 1000 * i / fs_in);
        y[i] = std::sin(2 * std::numbers::pi * 7000 * i / fs_in);
    }
    const auto rx = resample(x, fs_in, fs_out), ry = resample(y, fs_in, fs_out);
    ASSERT_EQ(rx.size(), 10000u);
    double err = 0, alias = 0;
    for (size_t i = 1000; i < 9000; ++i) {
        err = std::max(err, std::abs(rx[i] - std::sin(2 * std::numbers::pi * 1000 * i / fs_out)));
        alias = std::max(alias, std::abs(ry[i]));
    }
    EXPECT_LT(err, 1e-3);
    EXPECT_LT(alias, 1e-3);
}

}  // namespace

// Voicing behind an occlusion (ClosedTractVoicing): a constant flow into the closed tract
// raises the cavity pressure linearly, P_s = U·t/C, so the glottal drive reaches 0 when the
// transglottal pressure falls to the phonation threshold, at t = C·(P_L − P_th)/U; the walls'
// flow follows the filling flow through a first-order low-pass at their corner frequency; an
// open tract vents the cavity with the vent time constant.
TEST(ClosedTractVoicing, CavityPressureDriveAndWallFlowFollowTheirEquations) {
    ClosedTractSettings s;
    const double corner_hz = 170, T = 1e-5, U = 1e-4;
    ClosedTractVoicing v(s, corner_hz);
    const double t_stop = s.compliance_m3_pa * (s.lung_pressure_pa - s.threshold_pa) / U;  // 50 ms
    const double tau = 1 / (2 * std::numbers::pi * corner_hz);
    double t = 0, wall_at_tau = -1, drive_half = -1;
    while (v.drive() > 0 && t < 1) {
        const double w = v.tick(U, 0.0, T);
        t += T;
        if (wall_at_tau < 0 && t >= tau) wall_at_tau = w;
        if (drive_half < 0 && t >= 0.5 * t_stop) drive_half = v.drive();
        EXPECT_NEAR(v.cavityPressure_pa(), std::min(U * t / s.compliance_m3_pa, s.lung_pressure_pa),
                    1e-6 * s.lung_pressure_pa);
    }
    EXPECT_NEAR(t, t_stop, 2 * T);
    EXPECT_NEAR(wall_at_tau / U, 1 - std::exp(-1.0), 0.01);  // 63 % after one time constant
    EXPECT_NEAR(drive_half, std::sqrt(0.5), 0.01);           // √ of the transglottal pressure's share
    const double p0 = v.cavityPressure_pa();                 // release: vents in vent_time_s
    for (double tv = 0; tv < s.vent_time_s - 0.5 * T; tv += T) v.tick(0, 1.0, T);
    EXPECT_NEAR(v.cavityPressure_pa() / p0, std::exp(-1.0), 0.01);
    ClosedTractSettings off;
    off.enabled = false;
    ClosedTractVoicing none(off, corner_hz);
    EXPECT_EQ(none.tick(U, 0.0, T), 0.0);
    EXPECT_EQ(none.drive(), 1.0);
}
