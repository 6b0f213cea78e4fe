// The shipped 2D tongue model (biomech/data/tongue2d.json) and its reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "glossa/InputError.h"
#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/TongueModel.h"

using namespace glossa::biomech;

namespace {

TEST(TongueModel, ShippedModelHasTheGipsaMidSagittalGeometry) {
    const TongueModel m = readTongueModel(defaultTongueModelPath());
    EXPECT_EQ(m.mesh.nodeCount(), 120);                          // gipsa-tongue3d/README.md: 120 nodes,
    EXPECT_EQ(m.mesh.elementCount(), 102);                       // 102 quadrilaterals,
    EXPECT_NEAR(m.mesh.area(m.mesh.nodes_m) * 1e4, 28.3, 0.05);  // 28.3 cm² in all
    for (int e = 0; e < m.mesh.elementCount(); ++e) EXPECT_GT(m.mesh.elementArea(e, m.mesh.nodes_m), 0) << e;
    EXPECT_NO_THROW(FemBody(m.mesh, m.material));  // every element valid and counter-clockwise
    EXPECT_EQ(m.fixed_nodes.size(), 7u);
    EXPECT_EQ(m.hyoid_nodes.size(), 4u);
    ASSERT_EQ(m.walls.size(), 2u);  // incisor–palate–velum–pharynx; lower incisor and floor
    EXPECT_GT(m.walls[0].points_m.size(), 20u);
}

// The anatomy added from Maeda's outline: the upper incisor tip in front of the tongue tip and
// below the palate's front, the glottis below the tongue; nothing touches a wall at rest.
TEST(TongueModel, AddedAnatomyIsInPlace) {
    const TongueModel m = readTongueModel(defaultTongueModelPath());
    ASSERT_TRUE(m.landmarks.count("upper_incisor_tip") && m.landmarks.count("glottis"));
    double front = -1e9, bottom = 1e9;
    for (const auto& p : m.mesh.nodes_m) {
        front = std::max(front, p.x());
        bottom = std::min(bottom, p.y());
    }
    const Eigen::Vector2d incisor = m.landmarks.at("upper_incisor_tip"), glottis = m.landmarks.at("glottis");
    EXPECT_GT(incisor.x(), front + 0.005);
    EXPECT_LT(incisor.y(), m.walls[0].points_m[1].y());
    EXPECT_LT(glottis.y(), bottom - 0.01);
    EXPECT_EQ(m.walls[0].points_m.front(), incisor);
}

// The 2D muscle set, each with fibres and a stiffening region; every styloglossus
// fibre ends at the styloid process (upstream order: insertion → styloid), a fixed point behind
// and above the tongue.
TEST(TongueModel, HasTheTwoDimensionalMuscleSet) {
    const TongueModel m = readTongueModel(defaultTongueModelPath());
    for (const char* name : {"GGP", "GGA", "HG", "STY", "VERT", "SL", "IL", "GGM", "GH", "MH"}) {
        const Muscle* mu = m.muscle(name);
        ASSERT_NE(mu, nullptr) << name;
        EXPECT_FALSE(mu->fibers.empty()) << name;
        EXPECT_FALSE(mu->elements.empty()) << name;
        EXPECT_GT(mu->max_force_n, 0) << name;
        for (const auto& f : mu->fibers) EXPECT_GT(m.fiberLength(f, m.mesh.nodes_m), 0.005) << name;
    }
    double back = 1e9, top = -1e9;
    for (const auto& p : m.mesh.nodes_m) {
        back = std::min(back, p.x());
        top = std::max(top, p.y());
    }
    for (const auto& f : m.muscle("STY")->fibers) {
        const FiberPoint& styloid = f.points.back();
        ASSERT_EQ(styloid.kind, FiberPoint::Kind::fixed);
        EXPECT_LT(styloid.fixed_m.x(), back);
        EXPECT_GT(styloid.fixed_m.y(), top);
    }
}

TEST(TongueModel, BadFilesAreInputErrors) {
    // A folder of this test's own (parallel tests and other users share the temporary folder).
    const std::filesystem::path dir =
        std::filesystem::path(::testing::TempDir()) / ("glossa-TongueModel-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "bad_model.json").string();
    {
        std::ofstream out(path);
        out << "{\n \"format\": \"glossa-tongue-2d\",\n \"nodes\": [[0, 0],\n   [1, oops]]\n}\n";
    }
    try {
        readTongueModel(path);
        FAIL() << "accepted invalid JSON";
    } catch (const glossa::InputError& e) { EXPECT_EQ(e.line(), 4); }
    {
        std::ofstream out(path);
        out << "{\"format\": \"glossa-tongue-2d\", \"nodes\": [[0,0]], \"elements\": [[0,1,2,3]]}";
    }
    EXPECT_THROW(readTongueModel(path), glossa::InputError);
    EXPECT_THROW(readTongueModel("/nonexistent/model.json"), glossa::InputError);
    // An area function needs the outlines around the tongue: the reader names the missing one.
    std::ifstream in(defaultTongueModelPath());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string larynx = "\"name\": \"larynx\"";
    ASSERT_NE(text.find(larynx), std::string::npos);
    text.replace(text.find(larynx), larynx.size(), "\"name\": \"no_larynx\"");
    std::ofstream(path) << text;
    try {
        readTongueModel(path);
        FAIL() << "accepted a model whose area function lacks the larynx";
    } catch (const glossa::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'larynx'"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

// The speaker's anatomy is resolved from the file's named outlines and walls.
TEST(TongueModel, AnatomyComesFromTheNamedOutlines) {
    const TongueModel m = readTongueModel(defaultTongueModelPath());
    const SpeakerAnatomy& a = m.anatomy;
    EXPECT_EQ(a.grid.lines.size(), 31u);  // Maeda's semi-polar grid
    EXPECT_DOUBLE_EQ(a.grid.area_scale, 1.4);
    EXPECT_GT(a.grid.larynx_length_m, 0);
    const Wall* larynx = nullptr;
    for (const auto& o : m.outlines)
        if (o.name == "larynx") larynx = &o;
    ASSERT_NE(larynx, nullptr);
    EXPECT_EQ(a.glottis_front_m, larynx->points_m.front());
    EXPECT_EQ(a.glottis_rear_m, larynx->points_m.back());
    EXPECT_EQ(a.upper_wall_m.front(), m.landmarks.at("upper_incisor_tip"));
    EXPECT_EQ(a.lower_incisor_tip_m, m.walls[1].points_m.back());
    EXPECT_FALSE(a.laryngopharynx_m.empty());
}

}  // namespace
