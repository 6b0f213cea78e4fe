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
    // Closed: the three grid lines and the cuts through the contour's corners at 4.2 and 5.8 cm;
    // each closed cut gives two zero half sections; open: the cuts at 4.0 and 6.0 cm.
    int closed = 0;
    for (double a : af.area_m2) closed += a == 0;
    EXPECT_EQ(closed, 10);
    for (const auto& c : cuts) {
        const bool inside = c.inner.x_m > 0.0419 && c.inner.x_m < 0.0581;
        EXPECT_EQ(c.width_m == 0, inside) << "cut at x = " << c.inner.x_m;
    }
}

// A surface that meets the wall between two grid lines closes the tract there: the cut through
// the contour's point where it touches (the point where contact acts), not only grid lines.
TEST(MidSagittalToAreaFunction, ATongueTouchingTheWallBetweenGridLinesClosesTheTract) {
    Straight s = straight(0.010, 0.005, 20, 1.5, 1.5);
    // A peak 0.1 mm behind the wall at x = 4.25 cm, between the lines at 4.0 and 4.5 cm, which
    // both stay open (≈ 2.4 mm).
    s.outline.inner = {{0, 0}, {0.030, 0}, {0.0425, 0.0101}, {0.055, 0}, {0.105, 0}};
    std::vector<SagittalCut> cuts;
    const AreaFunction af = midSagittalToAreaFunction(s.grid, s.outline, {}, &cuts);
    EXPECT_EQ(af.minArea_m2(), 0);
    int closed = 0;
    for (const auto& c : cuts) {
        if (c.width_m > 0) continue;
        ++closed;
        EXPECT_EQ(c.line, 7);  // the stretch from the line at 4.0 cm
        EXPECT_NEAR(c.fraction, 0.5, 1e-9);
        EXPECT_NEAR(c.inner.x_m, 0.0425, 1e-12);
    }
    EXPECT_EQ(closed, 1);
    // Lowered 0.2 mm, 0.1 mm short of the wall: open, its area the law's at 0.1 mm.
    s.outline.inner[2].y_m = 0.0099;
    const AreaFunction open = midSagittalToAreaFunction(s.grid, s.outline, {});
    EXPECT_NEAR(open.minArea_m2(), 1.5 * std::pow(0.01, 1.5) * 1e-4, 1e-12);
}

// Between grid lines the cuts follow the family of lines the two span: a point between two
// lines tilted differently is cut along the interpolated direction with interpolated α, β.
TEST(MidSagittalToAreaFunction, CutsBetweenLinesInterpolateTheirDirectionAndLaw) {
    SagittalGrid grid;
    grid.lines = {{{0.00, -0.01}, {0.00, 0.04}, 1.0, 1.0}, {{0.01, -0.01}, {0.02, 0.04}, 2.0, 1.5}};
    MidSagittalOutline o;
    o.glottis_inner = {-0.01, 0};
    o.glottis_outer = {-0.01, 0.01};
    o.inner = {{-0.01, 0}, {0.005, 0}, {0.03, 0}};
    o.outer = {{-0.01, 0.01}, {0.04, 0.01}};
    std::vector<SagittalCut> cuts;
    midSagittalToAreaFunction(grid, o, {}, &cuts);
    ASSERT_EQ(cuts.size(), 4u);  // glottis, line 0, the point at x = 5 mm, line 1
    const SagittalCut& c = cuts[2];
    EXPECT_EQ(c.line, 0);
    // The family's line through (5 mm, 0): from (10·s, −10) mm along (10·s, 50) mm, it reaches
    // y = 0 at a fifth of its length, where x = 10·s + 2·s = 5 mm: s = 5/12.
    const double sf = 5.0 / 12;
    EXPECT_NEAR(c.fraction, sf, 1e-12);
    EXPECT_NEAR(c.inner.x_m, 0.005, 1e-12);
    EXPECT_NEAR(c.inner.y_m, 0, 1e-12);
    const double slope = 0.01 * sf / 0.05;  // dx/dy of the line
    EXPECT_NEAR(c.outer.x_m, 0.005 + 0.01 * slope, 1e-12);
    EXPECT_NEAR(c.outer.y_m, 0.01, 1e-12);
    const double d_cm = std::hypot(0.01 * slope, 0.01) * 100;
    // The midline through the cuts' midpoints is not parallel to the walls here; the width is
    // the cut corrected for it: check the law with the reported width.
    EXPECT_NEAR(c.area_m2, (1 + sf) * std::pow(c.width_m * 100, 1 + 0.5 * sf) * 1e-4, 1e-15);
    EXPECT_LE(c.width_m * 100, d_cm + 1e-12);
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
