// The chain-matrix transfer function against exact tube resonances (analytic_tubes.tsv) and
// the published loss ranges.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"
#include "glossa/acoustics/AreaFunction_to_TransferFunction.h"

using namespace glossa::acoustics;
using glossa::test::twoTube;

namespace {

TEST(TransferFunction, LosslessUniformTubeMatchesQuarterWaveResonances) {
    const AreaFunction af = AreaFunction::uniform(44, 0.00396825, 3e-4);
    const auto fm = areaFunctionFormants(af, TractAcoustics::lossless());
    const double expected[] = {501.1, 1503.4, 2505.7, 3508.0};
    ASSERT_GE(fm.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(fm[i].frequency_hz, expected[i], 0.005 * expected[i]) << "F" << i + 1;
        EXPECT_LT(fm[i].bandwidth_hz, 1e-3);  // lossless: poles on the jω axis
    }
}

// Every row of ../shared/reference/analytic_tubes.tsv, within 1 %.
TEST(TransferFunction, LosslessTubesMatchAnalyticTable) {
    std::ifstream in(glossa::test::sharedDir() + "/reference/analytic_tubes.tsv");
    ASSERT_TRUE(in) << "missing shared/reference/analytic_tubes.tsv";
    std::string line;
    int cases = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        std::string name, geometry, freqs;
        std::getline(ss, name, '\t');
        std::getline(ss, geometry, '\t');
        std::getline(ss, freqs, '\t');
        AreaFunction af;
        double L, A1, L1, A2, L2;
        if (std::sscanf(geometry.c_str(), "L=%lf", &L) == 1)
            af = AreaFunction::uniform(70, L / 70 * 1e-2, 3e-4);
        else if (std::sscanf(geometry.c_str(), "A1=%lf L1=%lf A2=%lf L2=%lf", &A1, &L1, &A2, &L2) == 4)
            af = twoTube(A1, L1, A2, L2);
        else
            FAIL() << "cannot read geometry " << geometry;
        FormantSearch search;
        search.max_hz = 6000;
        search.max_formants = 8;
        const auto fm = areaFunctionFormants(af, TractAcoustics::lossless(), search);
        std::stringstream fs(freqs);
        double f;
        size_t i = 0;
        while (fs >> f) {
            ASSERT_LT(i, fm.size()) << name;
            EXPECT_NEAR(fm[i].frequency_hz, f, 0.01 * f) << name << " resonance " << i + 1;
            ++i;
        }
        ++cases;
    }
    EXPECT_GE(cases, 10);
}

TEST(TransferFunction, LossyUniformTubeHasPublishedF1AndB1) {
    const AreaFunction af = AreaFunction::uniform(44, 0.00396825, 3e-4);
    const auto fm = areaFunctionFormants(af, TractAcoustics{});
    ASSERT_GE(fm.size(), 3u);
    EXPECT_GE(fm[0].frequency_hz, 470);
    EXPECT_LE(fm[0].frequency_hz, 545);
    EXPECT_GE(fm[0].bandwidth_hz, 25);
    EXPECT_LE(fm[0].bandwidth_hz, 150);
}

// Yielding walls raise F1 of a closed vowel (acoustics.md: ≈ +60–80 Hz for /i/); radiation
// lowers all formants (end correction).
TEST(TransferFunction, WallsRaiseClosedVowelF1AndRadiationLowersFormants) {
    const AreaFunction i_like = twoTube(8, 9, 1, 6);
    TractAcoustics hard = TractAcoustics::lossless(), walls = hard, rad = hard;
    walls.yielding_walls = true;
    rad.lip_radiation = true;
    const double f1_hard = areaFunctionFormants(i_like, hard)[0].frequency_hz;
    EXPECT_GT(areaFunctionFormants(i_like, walls)[0].frequency_hz - f1_hard, 25);
    const auto fr = areaFunctionFormants(i_like, rad), fh = areaFunctionFormants(i_like, hard);
    for (int i = 0; i < 3; ++i) EXPECT_LT(fr[i].frequency_hz, fh[i].frequency_hz);
}

// The pole search and the spectrum describe the same function: the peak of |H| on a fine grid
// lies at the pole frequency (to within the bandwidth's effect on a peak, ≪ 1 %).
TEST(TransferFunction, SpectrumPeaksAgreeWithPoles) {
    const AreaFunction af = twoTube(1, 9, 7, 8);
    const TractAcoustics ac;
    const auto fm = areaFunctionFormants(af, ac);
    for (int k = 0; k < 3; ++k) {
        std::vector<double> f;
        for (double x = fm[k].frequency_hz * 0.9; x < fm[k].frequency_hz * 1.1; x += 0.1) f.push_back(x);
        const auto db = transferMagnitude_db(af, ac, f);
        const size_t imax = std::max_element(db.begin(), db.end()) - db.begin();
        EXPECT_NEAR(f[imax], fm[k].frequency_hz, 0.01 * fm[k].frequency_hz) << "F" << k + 1;
    }
}

TEST(TransferFunction, LosslessDcGainIsOneAndOcclusionSilences) {
    const AreaFunction af = AreaFunction::uniform(20, 0.008, 3e-4);
    EXPECT_NEAR(transferMagnitude_db(af, TractAcoustics::lossless(), {0.0})[0], 0.0, 1e-9);
    AreaFunction closed = af;
    closed.area_m2[10] = 0;
    EXPECT_LT(transferMagnitude_db(closed, TractAcoustics{}, {500.0})[0], -60);
}

}  // namespace
