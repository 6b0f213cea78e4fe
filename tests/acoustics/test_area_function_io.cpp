// Area-function files: every malformed input is an InputError naming FILE:LINE.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "glossa/InputError.h"
#include "glossa/acoustics/AreaFunction_io.h"

using namespace glossa;
using namespace glossa::acoustics;

namespace {

int errorLine(const std::string& text) {
    try {
        parseAreaFunctionText(text, "t.csv");
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "t.csv");
        EXPECT_NE(std::string(e.what()).find("t.csv:" + std::to_string(e.line()) + ": "), std::string::npos);
        return e.line();
    }
    return -1;
}

TEST(AreaFunctionIo, ReadsSingleShapeInSI) {
    const auto seq = parseAreaFunctionText("length_cm,area_cm2\n0.5,3\n# comment\n\n1.5,2.5\n", "t.csv");
    ASSERT_EQ(seq.frames.size(), 1u);
    ASSERT_EQ(seq.frames[0].sections(), 2);
    EXPECT_DOUBLE_EQ(seq.frames[0].length_m[1], 0.015);
    EXPECT_DOUBLE_EQ(seq.frames[0].area_m2[0], 3e-4);
    EXPECT_NEAR(seq.frames[0].totalLength_m(), 0.02, 1e-15);
}

TEST(AreaFunctionIo, ReadsSequenceFrames) {
    const auto seq =
        parseAreaFunctionText("time_s,length_cm,area_cm2\n0,1,3\n0,1,3\n0.5,1,2\n0.5,1,2\n0.5,1,1\n", "t.csv");
    ASSERT_EQ(seq.frames.size(), 2u);
    EXPECT_EQ(seq.frames[1].sections(), 3);
    EXPECT_DOUBLE_EQ(seq.time_s[1], 0.5);
}

TEST(AreaFunctionIo, RejectsBadInputAtTheRightLine) {
    EXPECT_EQ(errorLine(""), 0);                                   // empty
    EXPECT_EQ(errorLine("length,area\n1,2\n"), 1);                 // unknown header
    EXPECT_EQ(errorLine("length_cm\n1\n"), 1);                     // missing column
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n1,x\n"), 3);     // non-numeric
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\nnan,2\n"), 3);   // NaN
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n0,2\n"), 3);     // zero length
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n-1,2\n"), 3);    // negative length
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n1,-0.1\n"), 3);  // negative area
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n"), 2);          // fewer than 2 sections
    EXPECT_EQ(errorLine("length_cm,area_cm2\n1,2\n1\n"), 3);       // missing field
    EXPECT_EQ(errorLine("length_cm,area_cm2\n"), 1);               // header only
    EXPECT_EQ(errorLine("time_s,length_cm,area_cm2\n0.2,1,2\n0.2,1,2\n0.1,1,2\n0.1,1,2\n"), 4);  // decreasing time
    EXPECT_EQ(errorLine(std::string("length_cm,area_cm2\n1,2\n\0\0", 25)), 1);                   // binary
}

TEST(AreaFunctionIo, ZeroAreaIsAnOcclusionNotAnError) {
    EXPECT_NO_THROW(parseAreaFunctionText("length_cm,area_cm2\n1,2\n1,0\n1,2\n", "t.csv"));
}

TEST(AreaFunctionIo, RoundTripsThroughText) {
    AreaFunction af = AreaFunction::uniform(5, 0.0035, 2.5e-4);
    af.area_m2[2] = 0;
    const auto back = parseAreaFunctionText(formatAreaFunction(af), "rt.csv").frames[0];
    ASSERT_EQ(back.sections(), 5);
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(back.length_m[i], af.length_m[i], 1e-12);
        EXPECT_NEAR(back.area_m2[i], af.area_m2[i], 1e-12);
    }
}

// The optional nasal_port_cm2 column: the port's area on the row at whose lip end it opens.
TEST(AreaFunctionIo, ReadsTheNasalPort) {
    const auto one = parseAreaFunctionText("length_cm,area_cm2,nasal_port_cm2\n2,3,0\n1.5,2,0.4\n3,3,0\n", "t.csv");
    EXPECT_DOUBLE_EQ(one.frames[0].nasal_port_area_m2, 0.4e-4);
    EXPECT_NEAR(one.frames[0].nasal_port_position_m, 0.035, 1e-15);
    const auto seq = parseAreaFunctionText(
        "time_s,length_cm,area_cm2,nasal_port_cm2\n0,1,3,0\n0,1,3,0\n0.1,1,3,0\n0.1,1,3,1.2\n0.1,1,3,0\n", "t.csv");
    ASSERT_EQ(seq.frames.size(), 2u);
    EXPECT_FALSE(seq.frames[0].nasalPortOpen());  // all zero: closed
    EXPECT_DOUBLE_EQ(seq.frames[1].nasal_port_area_m2, 1.2e-4);
    EXPECT_NEAR(seq.frames[1].nasal_port_position_m, 0.02, 1e-15);
    // Without the column every port is closed.
    EXPECT_FALSE(parseAreaFunctionText("length_cm,area_cm2\n1,2\n1,2\n", "t.csv").frames[0].nasalPortOpen());
}

TEST(AreaFunctionIo, RejectsBadNasalPortsAtTheRightLine) {
    EXPECT_EQ(errorLine("length_cm,area_cm2,nasal_port_cm2\n1,2,0\n1,2,-0.1\n1,2,0\n"), 3);   // negative
    EXPECT_EQ(errorLine("length_cm,area_cm2,nasal_port_cm2\n1,2,0\n1,2,11\n1,2,0\n"), 3);     // not cm²
    EXPECT_EQ(errorLine("length_cm,area_cm2,nasal_port_cm2\n1,2,0.3\n1,2,0.3\n1,2,0\n"), 3);  // two ports
    EXPECT_EQ(errorLine("length_cm,area_cm2,nasal_port_cm2\n1,2,0\n1,2,0.3\n"), 3);           // at the lips
    EXPECT_EQ(errorLine("time_s,length_cm,area_cm2,nasal_port_cm2\n0,1,2,0\n0,1,2,0.3\n0.1,1,2,0\n0.1,1,2,0\n"),
              3);                                                                  // a frame's lips
    EXPECT_EQ(errorLine("nasal_port_cm2,length_cm,area_cm2\n0,1,2\n0,1,2\n"), 1);  // column order
    EXPECT_EQ(errorLine("length_cm,area_cm2,nasal_port_cm2\n1,2\n1,2,0\n"), 2);    // missing field
}

// Writing puts the port at a row's end, splitting the section it falls inside; reading it back
// gives the same tract, port and place. Without an open port the format is the old one.
TEST(AreaFunctionIo, NasalPortRoundTripsThroughText) {
    AreaFunction af = AreaFunction::uniform(4, 0.01, 2e-4);
    EXPECT_EQ(formatAreaFunction(af).substr(0, 19), "length_cm,area_cm2\n");
    af.nasal_port_area_m2 = 0.35e-4;
    af.nasal_port_position_m = 0.025;  // inside the third section
    const auto back = parseAreaFunctionText(formatAreaFunction(af), "rt.csv").frames[0];
    EXPECT_EQ(back.sections(), 5);
    EXPECT_NEAR(back.totalLength_m(), 0.04, 1e-12);
    EXPECT_NEAR(back.nasal_port_area_m2, 0.35e-4, 1e-12);
    EXPECT_NEAR(back.nasal_port_position_m, 0.025, 1e-9);
    AreaFunctionSequence seq{{0.0, 0.1}, {AreaFunction::uniform(4, 0.01, 2e-4), af}};
    const auto seq_back = parseAreaFunctionText(formatAreaFunctionSequence(seq), "rt.csv");
    EXPECT_FALSE(seq_back.frames[0].nasalPortOpen());
    EXPECT_NEAR(seq_back.frames[1].nasal_port_position_m, 0.025, 1e-9);
}

TEST(AreaFunction, UniformResamplingConservesVolume) {
    AreaFunction af;
    af.length_m = {0.03, 0.05, 0.02};
    af.area_m2 = {1e-4, 4e-4, 2e-4};
    for (int n : {3, 7, 10, 44}) {
        std::vector<double> a(n);
        resampleUniform(af, n, a.data());
        double vol = 0;
        for (double x : a) vol += x * af.totalLength_m() / n;
        EXPECT_NEAR(vol, 0.03 * 1e-4 + 0.05 * 4e-4 + 0.02 * 2e-4, 1e-15) << n;
    }
}

// An occlusion shorter than the new sections survives resampling wherever it falls on the grid
// (averaged away it would open the waveguide for a control period and fire a release burst
// inside a closure); open tubes are resampled as before.
TEST(AreaFunction, UniformResamplingKeepsAShortOcclusionClosed) {
    // Sections of 4 mm; the 1-mm occlusion inside one of them, or across the boundary at 40 mm.
    for (const auto& [where, sections] : {std::pair{0.0305, 1}, {0.0345, 1}, {0.0395, 2}}) {
        AreaFunction af;
        af.length_m = {where, 0.001, 0.08 - where};
        af.area_m2 = {3e-4, 0, 2e-4};
        std::vector<double> a(20);
        resampleUniform(af, 20, a.data());
        EXPECT_LT(*std::min_element(a.begin(), a.end()), kOcclusionArea_m2) << where;
        EXPECT_EQ(std::count_if(a.begin(), a.end(), [](double x) { return x < kOcclusionArea_m2; }), sections) << where;
    }
}

}  // namespace
