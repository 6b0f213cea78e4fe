// VocalTract: the tongue's surface among the model's fixed outlines, cut by the speaker's grid.
// At rest the tract is open from the glottis to the lips with the lip tube last; the outline
// follows the tongue wherever it moves; a tongue pushed into the palate closes the tract.
#include <gtest/gtest.h>

#include "SpeechChecks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "glossa/LipTube.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/synth/VocalTract.h"

using namespace glossa;

namespace {

const biomech::TongueModel& model() { return glossa::test::shippedModel(); }

}  // namespace

TEST(VocalTract, AtRestTheTractIsOpenGlottisToLipsWithTheLipTubeLast) {
    const synth::VocalTract tract(model());
    EXPECT_EQ(tract.grid().lines.size(), model().anatomy.grid.lines.size());
    EXPECT_EQ(tract.grid().area_scale, model().anatomy.grid.area_scale);
    EXPECT_EQ(tract.grid().larynx_length_m, model().anatomy.grid.larynx_length_m);
    const LipTube lips{.length_m = 0.012, .opening_height_m = 0.008, .opening_width_m = 0.040};
    const acoustics::AreaFunction af = tract.areaFunction(model().mesh.nodes_m, lips);
    ASSERT_GE(af.sections(), 20);
    // The lip tube: two equal sections of half its length with the ellipse's area.
    const int n = af.sections();
    for (int k : {n - 2, n - 1}) {
        EXPECT_DOUBLE_EQ(af.length_m[k], 0.5 * lips.length_m) << k;
        EXPECT_DOUBLE_EQ(af.area_m2[k], lips.area_m2()) << k;
    }
    EXPECT_NEAR(lips.area_m2(), std::numbers::pi * 0.25 * 0.008 * 0.040, 1e-15);
    // Open everywhere, of a man's length (glossa's neutral tract is 17.4 cm with a 1-cm lip tube).
    EXPECT_GT(af.minArea_m2(), 0.0);
    const double behind_lips_m = af.totalLength_m() - lips.length_m;
    EXPECT_GT(behind_lips_m, 0.14);
    EXPECT_LT(behind_lips_m, 0.18);
}

TEST(VocalTract, TheOutlineFollowsTheTongue) {
    const synth::VocalTract tract(model());
    std::vector<Eigen::Vector2d> x = model().mesh.nodes_m;
    for (auto& p : x) p += Eigen::Vector2d(0.002, -0.001);  // the whole tongue 2 mm forward, 1 mm down
    const acoustics::MidSagittalOutline o = tract.outline(x);
    // Every tongue surface node lies on the inner contour (the spline passes through them).
    for (int node : tract.tongueNodes()) {
        const bool found = std::any_of(o.inner.begin(), o.inner.end(), [&](const acoustics::Point2& p) {
            return std::abs(p.x_m - x[node].x()) < 1e-12 && std::abs(p.y_m - x[node].y()) < 1e-12;
        });
        EXPECT_TRUE(found) << "tongue node " << node;
    }
    // The fixed walls do not move with it.
    const acoustics::MidSagittalOutline rest = tract.outline(model().mesh.nodes_m);
    ASSERT_EQ(o.outer.size(), rest.outer.size());
    for (size_t k = 0; k < o.outer.size(); ++k) EXPECT_EQ(o.outer[k].x_m, rest.outer[k].x_m);
    EXPECT_EQ(o.glottis_inner.y_m, rest.glottis_inner.y_m);
}

TEST(VocalTract, ATongueInThePalateClosesTheTract) {
    const synth::VocalTract tract(model());
    std::vector<Eigen::Vector2d> x = model().mesh.nodes_m;
    for (auto& p : x) p.y() += 0.03;  // 3 cm up: through the palate
    const acoustics::AreaFunction af = tract.areaFunction(x, LipTube{});
    EXPECT_EQ(af.minArea_m2(), 0.0);
    EXPECT_GT(tract.areaFunction(model().mesh.nodes_m, LipTube{}).minArea_m2(), 1e-6);  // 0.01 cm² at rest
}

TEST(VocalTract, AModelWithoutAnAreaFunctionGridIsRefused) {
    biomech::TongueModel m = model();
    m.anatomy.grid.lines.resize(1);
    EXPECT_THROW(synth::VocalTract{m}, std::invalid_argument);
}
