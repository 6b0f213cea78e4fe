// Criterion: Praat (the field's reference tracker, ceiling 5000 Hz) measures on the waveguide's
// audio the formants that the transfer function computes for the same area function, within
// 3 % or 20 Hz (whichever is larger), F1–F3. Runs the real `glossa tube` and Praat.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "TestSupport.h"
#include "glossa/AtomicFile.h"
#include "glossa/acoustics/AreaFunction_io.h"
#include "glossa/acoustics/AreaFunction_to_Formants.h"

using namespace glossa::acoustics;
using namespace glossa::test;

namespace {

void expectPraatAgrees(const std::string& name, const AreaFunction& af) {
    const std::string csv = tempPath(name + ".csv"), wav = tempPath(name + ".wav");
    glossa::writeTextFileAtomically(csv, formatAreaFunction(af));
    std::string cmd = "'";  // built with += : GCC 12 warns falsely on "literal" + string (bug 105651)
    cmd += glossaProgram();
    cmd += "' tube '" + csv + "' -o '" + wav + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto praat = praatMeanFormants(wav, 5000);
    ASSERT_TRUE(praat.has_value()) << "Praat failed on " << wav;
    const auto fm = areaFunctionFormants(af, TractAcoustics{});
    for (int k = 0; k < 3; ++k) {
        const double f = fm[k].frequency_hz;
        EXPECT_NEAR((*praat)[k], f, std::max(0.03 * f, 20.0)) << name << " F" << k + 1;
    }
}

class PraatAgreement : public ::testing::Test {
protected:
    void SetUp() override {
        if (!praatAvailable()) FAIL() << "praat is not installed (tools/scripts/install-deps.sh installs it)";
    }
};

TEST_F(PraatAgreement, UniformTube) { expectPraatAgrees("uniform", AreaFunction::uniform(44, 0.00396825, 3e-4)); }
TEST_F(PraatAgreement, TwoTubeA) { expectPraatAgrees("two_tube_a", twoTube(1, 9, 7, 8)); }
TEST_F(PraatAgreement, TwoTubeI) { expectPraatAgrees("two_tube_i", twoTube(8, 9, 1, 6)); }
TEST_F(PraatAgreement, Tract16_9cm) { expectPraatAgrees("tract_16_9", AreaFunction::uniform(40, 0.169 / 40, 3e-4)); }
// A smooth, realistic shape (schwa-like with a pharyngeal narrowing) that is on no Δz grid.
TEST_F(PraatAgreement, SmoothVowelShape) {
    AreaFunction af;
    for (int i = 0; i < 34; ++i) {
        af.length_m.push_back(0.005);
        af.area_m2.push_back((2.5 + 1.5 * std::sin(0.19 * i + 0.4)) * 1e-4);
    }
    expectPraatAgrees("smooth", af);
}

}  // namespace
