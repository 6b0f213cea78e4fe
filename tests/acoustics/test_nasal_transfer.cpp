// The nasal branch in the frequency domain: the branched chain matrices against the closed-form
// resonances and antiresonances of three uniform tubes meeting at a port, the closed port
// against the unbranched tract, and the spectrum against the poles and zeros.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

using namespace glossa::acoustics;

namespace {

constexpr double kPi = std::numbers::pi;

// A uniform tube of `length_cm`, in sections of 0.25 cm.
AreaFunction tube(double area_cm2, double length_cm) {
    const int n = static_cast<int>(std::lround(length_cm / 0.25));
    return AreaFunction::uniform(n, length_cm / n * 1e-2, area_cm2 * 1e-4);
}

AreaFunction join(AreaFunction a, const AreaFunction& b) {
    a.length_m.insert(a.length_m.end(), b.length_m.begin(), b.length_m.end());
    a.area_m2.insert(a.area_m2.end(), b.area_m2.begin(), b.area_m2.end());
    return a;
}

// Roots of a continuous g on [lo, hi]: sign changes on a 0.5 Hz grid, bisected.
std::vector<double> roots(const std::function<double(double)>& g, double lo, double hi) {
    std::vector<double> out;
    for (double a = lo; a < hi; a += 0.5) {
        double x0 = a, x1 = a + 0.5;
        if ((g(x0) > 0) == (g(x1) > 0)) continue;
        for (int i = 0; i < 60; ++i) {
            const double m = 0.5 * (x0 + x1);
            ((g(m) > 0) == (g(x0) > 0) ? x0 : x1) = m;
        }
        out.push_back(0.5 * (x0 + x1));
    }
    return out;
}

// Lossless (hard walls, ideal open ends, closed glottis) with a uniform nose.
TractAcoustics losslessWithNose(double area_cm2, double length_cm) {
    TractAcoustics ac = TractAcoustics::lossless();
    ac.nasal.cavity = tube(area_cm2, length_cm);
    return ac;
}

// Three uniform tubes meeting at the port (cm², m): back (glottis closed) A_b × L_b, front A_f ×
// L_f (its lips closed by a 0.5 cm occlusion, or open), nose A_n × L_n open at the nostrils.
constexpr double Ab = 3, Lb = 0.09, Af = 3, Lf = 0.08, An = 1, Ln = 0.11;
double wavenumber(double f_hz) { return 2 * kPi * f_hz / 350.0; }

AreaFunction threeTubes(bool lips_closed) {
    AreaFunction af = join(tube(Ab, 9), tube(Af, 8));
    if (lips_closed) af = join(af, tube(0, 0.5));
    af.nasal_port_area_m2 = An * 1e-4;
    af.nasal_port_position_m = Lb;
    return af;
}

FormantSearch wide() {
    FormantSearch s;
    s.max_formants = 12;
    s.max_hz = 5000;
    s.grid_step_hz = 5;
    return s;
}

void expectSame(const std::vector<Formant>& got, const std::vector<double>& want, double rel, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    double worst = 0;
    for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_NEAR(got[i].frequency_hz, want[i], rel * want[i]) << what << " " << i + 1;
        EXPECT_LT(std::abs(got[i].bandwidth_hz), 1e-3) << what << " " << i + 1 << ": lossless, on the jω axis";
        worst = std::max(worst, std::abs(got[i].frequency_hz / want[i] - 1));
    }
    std::printf("%zu %ss below 5 kHz, largest error %.1e\n", want.size(), what, worst);
}

// Back tube (glottis closed) A_b × L_b, front tube A_f × L_f closed at the lips by an occlusion,
// nose A_n × L_n open at the nostrils, all meeting at the port. At the port the admittances
// looking out sum to zero: A_b·tan kL_b + A_f·tan kL_f − A_n·cot kL_n = 0 (c = 350 m/s), i.e.
//   A_b sin kL_b cos kL_f sin kL_n + A_f sin kL_f cos kL_b sin kL_n − A_n cos kL_n cos kL_b cos kL_f = 0;
// the output (all of it through the nose) vanishes where the closed side branch shorts the port,
// tan kL_f = ∞: the quarter-wave zeros f = (2m − 1)·c/(4·L_f).
TEST(NasalTransfer, ClosedSideBranchHasQuarterWaveZerosAndTheBranchedResonances) {
    const AreaFunction af = threeTubes(true);
    const TractAcoustics ac = losslessWithNose(An, 11);
    const std::vector<double> poles = roots(
        [&](double f) {
            const double b = wavenumber(f) * Lb, fr = wavenumber(f) * Lf, n = wavenumber(f) * Ln;
            return Ab * std::sin(b) * std::cos(fr) * std::sin(n) + Af * std::sin(fr) * std::cos(b) * std::sin(n) -
                   An * std::cos(n) * std::cos(b) * std::cos(fr);
        },
        50, 5000);
    ASSERT_GE(poles.size(), 8u);
    expectSame(areaFunctionFormants(af, ac, wide()), poles, 2e-3, "pole");
    expectSame(areaFunctionZeros(af, ac, wide()), {350 / (4 * Lf), 3 * 350 / (4 * Lf)}, 2e-3, "zero");
}

// All three ends open (lips and nostrils p = 0, glottis closed):
//   poles: A_b sin kL_b sin kL_f sin kL_n − A_f cos kL_f cos kL_b sin kL_n − A_n cos kL_n cos kL_b sin kL_f = 0;
//   zeros of the SUMMED flow U_lips + U_nostrils ∝ P·(A_f/sin kL_f + A_n/sin kL_n):
//   sin kL_f/A_f + sin kL_n/A_n = 0 (either output alone would vanish at sin kL = 0 instead).
TEST(NasalTransfer, OpenEndsSumTheLipsAndNostrilsFlow) {
    const AreaFunction af = threeTubes(false);
    const TractAcoustics ac = losslessWithNose(An, 11);
    const std::vector<double> poles = roots(
        [&](double f) {
            const double b = wavenumber(f) * Lb, fr = wavenumber(f) * Lf, n = wavenumber(f) * Ln;
            return Ab * std::sin(b) * std::sin(fr) * std::sin(n) - Af * std::cos(fr) * std::cos(b) * std::sin(n) -
                   An * std::cos(n) * std::cos(b) * std::sin(fr);
        },
        50, 5000);
    const std::vector<double> zeros = roots(
        [&](double f) { return std::sin(wavenumber(f) * Lf) / Af + std::sin(wavenumber(f) * Ln) / An; }, 50, 5000);
    ASSERT_GE(zeros.size(), 3u);
    expectSame(areaFunctionFormants(af, ac, wide()), poles, 2e-3, "pole");
    expectSame(areaFunctionZeros(af, ac, wide()), zeros, 2e-3, "zero");
}

AreaFunction neutral() { return tube(3, 17.5); }

// A closed port is the unbranched tract, bit for bit, wherever it is placed; and as the port
// closes the branched system tends to the unbranched one (no jump at closure): its spectrum to
// 0.001 dB and its poles to 0.01 Hz — the nose's own resonances, roots of D that N cancels, are
// no poles of H.
TEST(NasalTransfer, ClosingThePortGivesTheUnbranchedTract) {
    const TractAcoustics ac;
    const AreaFunction oral = neutral();
    AreaFunction closed = oral;
    closed.nasal_port_position_m = 0.09;
    const std::vector<double> f = {0, 100, 500, 1234.5, 4000};
    EXPECT_EQ(transferMagnitude_db(closed, ac, f), transferMagnitude_db(oral, ac, f));
    const auto fo = areaFunctionFormants(oral, ac), fc = areaFunctionFormants(closed, ac);
    ASSERT_EQ(fo.size(), fc.size());
    for (size_t i = 0; i < fo.size(); ++i) {
        EXPECT_EQ(fo[i].frequency_hz, fc[i].frequency_hz);
        EXPECT_EQ(fo[i].bandwidth_hz, fc[i].bandwidth_hz);
    }
    EXPECT_TRUE(areaFunctionZeros(closed, ac).empty());
    AreaFunction tiny = closed;
    tiny.nasal_port_area_m2 = 1e-12;  // 10⁻⁸ cm²
    const auto dt = transferMagnitude_db(tiny, ac, f), d0 = transferMagnitude_db(oral, ac, f);
    for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(dt[i], d0[i], 1e-3) << f[i] << " Hz";
    FormantSearch many;
    many.max_formants = 12;
    many.grid_step_hz = 2;  // each nasal pole lies within Hz of its cancelling zero, and may lie near an oral pole
    const auto ft = areaFunctionFormants(tiny, ac, many), zt = areaFunctionZeros(tiny, ac, many);
    auto nearest = [](const std::vector<Formant>& in, double at_hz) {
        double d = 1e9;
        for (const Formant& q : in) d = std::min(d, std::abs(q.frequency_hz - at_hz));
        return d;
    };
    const auto fo_all = areaFunctionFormants(oral, ac, many);
    ASSERT_EQ(ft.size(), fo_all.size());
    for (const Formant& p : fo_all) EXPECT_LT(nearest(ft, p.frequency_hz), 0.01) << p.frequency_hz << " Hz";
    EXPECT_GE(zt.size(), 3u);  // the zeros are there, each cancelling a root of D
}

// The spectrum (grid, section-major) and the root search (complex s) evaluate the same N/D:
// with every loss on and the port open, |N/D| at s = j2πf agrees with the grid to 10⁻⁶ dB, and
// |N(j2πf)| is least within 1 % of each zero's frequency (a lossy zero lies off the jω axis).
TEST(NasalTransfer, LossySpectrumIsTheRootSearchsFunction) {
    const TractAcoustics ac;
    AreaFunction af = neutral();
    af.area_m2.back() = 0;  // lips closed: an /m/-like tube
    af.nasal_port_area_m2 = 0.5e-4;
    af.nasal_port_position_m = 0.0905;  // inside a section: split there
    const TransferFunction h(af, ac);
    std::vector<double> f;
    for (double x = 10; x < 6000; x += 97.3) f.push_back(x);
    const auto db = transferMagnitude_db(af, ac, f);
    for (size_t i = 0; i < f.size(); ++i) {
        const cplx s(0, 2 * kPi * f[i]);
        EXPECT_NEAR(db[i], 20 * std::log10(std::abs(h.numerator(s) / h.denominator(s))), 1e-6) << f[i] << " Hz";
    }
    const auto zeros = areaFunctionZeros(af, ac);
    ASSERT_GE(zeros.size(), 2u);
    for (const Formant& z : zeros) {
        std::vector<double> near;
        for (double x = 0.95 * z.frequency_hz; x <= 1.05 * z.frequency_hz; x += 0.5) near.push_back(x);
        const std::vector<double> n_db = transferGrid_db(af, ac, near).numerator_db;
        const size_t least = static_cast<size_t>(std::min_element(n_db.begin(), n_db.end()) - n_db.begin());
        EXPECT_NEAR(near[least], z.frequency_hz, 0.01 * z.frequency_hz);
        EXPECT_GT(z.bandwidth_hz, 0);  // a lossy side branch: its zero in the left half-plane
    }
}

}  // namespace
