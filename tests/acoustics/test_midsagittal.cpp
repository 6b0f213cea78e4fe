// MidSagittal_to_AreaFunction against geometry whose answer is known: a straight tract between
// parallel walls (A = α·d^β at every cut, lengths = the line spacing), an oblique grid line
// (the obliquity correction), an occlusion (a zero area), the lip tube's ellipse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "glossa/acoustics/MidSagittal_to_AreaFunction.h"

using namespace glossa::acoustics;

namespace {

// A straight tract along x from 0 to `length`: inner wall y = 0 (or `bump` between x0 and x1),
// outer wall y = d; grid lines perpendicular every `step`, from y = −1 cm to y = 4 cm.
struct Straight {
    SagittalGrid grid;
    MidSagittalOutline outline;
};

Straight straight(double d_m, double step_m, int lines, double alpha, double beta) {
    Straight s;
    for (int k = 1; k <= lines; ++k) s.grid.lines.push_back({{k * step_m, -0.01}, {k * step_m, 0.04}, alpha, beta});
    s.grid.area_scale = 1;
    const double end = (lines + 1) * step_m;
    s.outline.inner = {{0, 0}, {end, 0}};
    s.outline.outer = {{0, d_m}, {end, d_m}};
    s.outline.glottis_inner = {0, 0};
    s.outline.glottis_outer = {0, d_m};
    return s;
}

double total(const std::vector<double>& v, size_t n) {
    double s = 0;
    for (size_t i = 0; i < n; ++i) s += v[i];
    return s;
}

}  // namespace

TEST(MidSagittalToAreaFunction, ParallelWallsGiveTheLawAtEveryCut) {
    const double d = 0.012, alpha = 1.7, beta = 1.4;
    Straight s = straight(d, 0.005, 20, alpha, beta);
    std::vector<SagittalCut> cuts;
    const AreaFunction af = midSagittalToAreaFunction(
        s.grid, s.outline, glossa::LipTube{.length_m = 0.01, .opening_height_m = 0.01, .opening_width_m = 0.04}, &cuts);
    ASSERT_EQ(cuts.size(), 21u);  // the glottis + 20 lines
    const double expected = alpha * std::pow(d * 100, beta) * 1e-4;
    for (int k = 0; k < af.sections() - 2; ++k) EXPECT_NEAR(af.area_m2[k], expected, 1e-12 * expected) << k;
    // Midline from the glottis (x = 0) to the last line (x = 0.1 m), then the 1 cm lip tube.
    EXPECT_NEAR(total(af.length_m, af.length_m.size() - 2), 0.100, 1e-12);
    EXPECT_NEAR(af.totalLength_m(), 0.110, 1e-12);
    EXPECT_NEAR(af.lipArea_m2(), std::numbers::pi * 0.005 * 0.02, 1e-15);
}

TEST(MidSagittalToAreaFunction, ObliqueLinesAreCorrectedToTheWidthAcrossTheMidline) {
    Straight s = straight(0.010, 0.005, 10, 1, 1);
    for (auto& g : s.grid.lines) g.outer.x_m += 0.05 * std::tan(30 * std::numbers::pi / 180);  // lines tilted 30°
    std::vector<SagittalCut> cuts;
    midSagittalToAreaFunction(s.grid, s.outline, {}, &cuts);
    for (size_t k = 2; k + 2 < cuts.size(); ++k)
        EXPECT_NEAR(cuts[k].width_m, 0.010, 1e-9) << k;  // d·cos 30° ⋅ 1/cos 30°
}

TEST(MidSagittalToAreaFunction, ATongueAtTheWallClosesTheTract) {
    Straight s = straight(0.010, 0.005, 20, 1.5, 1.5);
    // The tongue rises to the wall between x = 4.2 and 5.8 cm (covering the lines at 4.5, 5, 5.5 cm),
    // and even 0.2 mm past it.
    s.outline.inner = {{0, 0}, {0.040, 0}, {0.042, 0.0102}, {0.058, 0.0102}, {0.060, 0}, {0.105, 0}};
    std::vector<SagittalCut> cuts;
    const AreaFunction af = midSagittalToAreaFunction(s.grid, s.outline, {}, &cuts);
    int closed = 0;
    for (double a : af.area_m2) closed += a == 0;
    EXPECT_EQ(closed, 6);  // two half sections per closed line
    for (const auto& c : cuts)
        if (c.line >= 8 && c.line <= 10) { EXPECT_EQ(c.width_m, 0) << c.line; }
}

TEST(MidSagittalToAreaFunction, TheLarynxLawAppliesNearTheGlottisOnly) {
    Straight s = straight(0.010, 0.005, 20, 1.8, 1.2);
    s.grid.larynx_length_m = 0.012;
    s.grid.larynx_alpha = 0.78;
    s.grid.larynx_beta = 0.70;
    std::vector<SagittalCut> cuts;
    midSagittalToAreaFunction(s.grid, s.outline, {}, &cuts);
    EXPECT_NEAR(cuts[0].area_m2, 0.78e-4, 1e-12);  // glottis, w = 1 cm
    EXPECT_NEAR(cuts[2].area_m2, 0.78e-4, 1e-12);  // 1 cm above it
    EXPECT_NEAR(cuts[3].area_m2, 1.8e-4, 1e-12);   // 1.5 cm: the pharyngeal law
}

TEST(MidSagittalToAreaFunction, LinesMissingTheOutlineAreLeftOut) {
    Straight s = straight(0.010, 0.005, 10, 1, 1);
    s.grid.lines.insert(s.grid.lines.begin(), {{-0.02, -0.01}, {-0.02, 0.04}, 1, 1});  // before the glottis
    std::vector<SagittalCut> cuts;
    midSagittalToAreaFunction(s.grid, s.outline, {}, &cuts);
    EXPECT_EQ(cuts.size(), 11u);
    s.outline.inner = {{0, 0}, {0.001, 0}};
    EXPECT_THROW(midSagittalToAreaFunction(s.grid, s.outline, {}), std::invalid_argument);
}
