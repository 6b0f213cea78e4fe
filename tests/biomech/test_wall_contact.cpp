// Wall contact (biomech/WallContact.h): the force on a moving contact point is C¹ in its depth,
// so that IDA's error control does not stall where a point crosses the penalty's onset.
#include <gtest/gtest.h>

#include <cmath>

#include "ShippedModel.h"
#include "glossa/biomech/Polyline.h"
#include "glossa/biomech/TongueSurface.h"
#include "glossa/biomech/WallContact.h"

using namespace glossa;
using namespace glossa::biomech;

namespace {

using test::model;

// One surface node pushed behind the palate–velum wall, moving into it, at depths just below and
// just above the penalty's onset δ: ∂f/∂x of that node must agree on both sides (the penalty and
// the damping's fade are C¹), and f itself too.
TEST(WallContact, ForceOfAMovingPointIsContinuouslyDifferentiableAtTheOnset) {
    const TongueModel& m = model();
    const ContactLaw law;
    WallContact contact(m, law);
    std::vector<Eigen::Triplet<double>> entries;
    contact.patternEntries(entries);
    const int n = 2 * m.mesh.nodeCount();
    SparseMatrix P(n, n);
    P.setFromTriplets(entries.begin(), entries.end());
    P.makeCompressed();
    contact.bindPattern(P);
    const auto& wall = m.walls.front().points_m;
    const size_t seg = wall.size() / 2;  // a segment of the palate, interior point
    const Eigen::Vector2d d = wall[seg + 1] - wall[seg], foot = wall[seg] + 0.5 * d;
    const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()).normalized();  // towards the tract
    const int node = findTongueSurface(m.mesh).contour[5];
    // The node at a given depth behind the wall (measured along the wall's interpolated normal,
    // as contact does), moving into it; its force and its block of ∂f/∂x.
    auto evaluate = [&](double depth, Eigen::Vector2d& f_node, Eigen::Matrix2d& K) {
        Vector x(n), v = Vector::Zero(n), f;
        for (int k = 0; k < m.mesh.nodeCount(); ++k) x.segment<2>(2 * k) = m.mesh.nodes_m[k];
        v.segment<2>(2 * node) = -0.2 * inward;  // 20 cm/s into the wall
        SparseMatrix dfdx = P, dfdv = P;
        WallContact::Totals t;
        double s = depth;
        for (int it = 0; it < 4; ++it) {  // the depth contact measures differs from s by O(µm²/mm)
            x.segment<2>(2 * node) = foot - s * inward;
            f = Vector::Zero(n);
            dfdx.coeffs().setZero();
            dfdv.coeffs().setZero();
            contact.add(x, v, f, &dfdx, &dfdv, &t);
            s += depth - t.penetration_m;
        }
        EXPECT_NEAR(t.penetration_m, depth, 1e-12) << "the node should be the deepest point, at the set depth";
        f_node = f.segment<2>(2 * node);
        K = Eigen::MatrixXd(dfdx).block<2, 2>(2 * node, 2 * node);
    };
    const double eps = 1e-9;
    Eigen::Vector2d f_below, f_above;
    Eigen::Matrix2d K_below, K_above;
    evaluate(law.onset_m - eps, f_below, K_below);
    evaluate(law.onset_m + eps, f_above, K_above);
    ASSERT_GT(K_above.norm(), 0) << "the node should touch the wall";
    EXPECT_LT((f_above - f_below).norm(), 2 * K_above.norm() * 2 * eps) << "f jumps at the onset";
    EXPECT_LT((K_above - K_below).norm(), 1e-3 * K_above.norm()) << "∂f/∂x jumps at the onset:\n"
                                                                 << K_below << "\nvs\n"
                                                                 << K_above;
}

// Behind a vertex where the wall turns towards the tract, the nearest wall point jumps from one
// segment to the next across the bisector; the depth, measured from the foot along the wall's
// interpolated normal field, must not jump with it. A node 0.2 mm behind every interior vertex of
// every wall, moved 1 nm to either side of the vertex normal: the depths agree to O(nm).
TEST(WallContact, DepthIsContinuousBehindEveryVertex) {
    const TongueModel& m = model();
    WallContact contact(m, ContactLaw{});
    const int n = 2 * m.mesh.nodeCount(), node = findTongueSurface(m.mesh).contour[5];
    auto depthAt = [&](const Eigen::Vector2d& p) {
        Vector x(n), v = Vector::Zero(n), f = Vector::Zero(n);
        for (int k = 0; k < m.mesh.nodeCount(); ++k) x.segment<2>(2 * k) = m.mesh.nodes_m[k];
        x.segment<2>(2 * node) = p;
        WallContact::Totals t;
        contact.add(x, v, f, nullptr, nullptr, &t);
        return t.penetration_m;
    };
    double worst = 0;
    int tested = 0;
    for (const auto& wall : m.walls) {
        const auto& w = wall.points_m;
        for (size_t i = 1; i + 1 < w.size(); ++i) {
            const Eigen::Vector2d a = (w[i] - w[i - 1]).normalized(), b = (w[i + 1] - w[i]).normalized();
            const Eigen::Vector2d nv = (Eigen::Vector2d(-a.y(), a.x()) + Eigen::Vector2d(-b.y(), b.x())).normalized();
            const Eigen::Vector2d tangent(nv.y(), -nv.x()), behind = w[i] - 2e-4 * nv;
            const double before = depthAt(behind - 1e-9 * tangent), after = depthAt(behind + 1e-9 * tangent);
            if (before <= 0 || after <= 0) continue;  // not the deepest point (another wall, an open end)
            worst = std::max(worst, std::abs(after - before));
            ++tested;
        }
    }
    ASSERT_GT(tested, 40);
    EXPECT_LT(worst, 1e-8) << "the largest jump in depth across a vertex's bisector, m";
}

}  // namespace

// A place along a wall and back: the point at an arc position lies on the wall, and its arc
// position is the one asked for (at vertices, inside segments and beyond the ends, clamped).
TEST(WallPolyline, ArcPositionAndPointAtItAreInverse) {
    const auto& wall = model().walls.front().points_m;
    double length = 0;
    for (size_t i = 0; i + 1 < wall.size(); ++i) length += (wall[i + 1] - wall[i]).norm();
    for (double s = 0; s <= length; s += length / 97) {
        const Eigen::Vector2d p = biomech::pointAtArcPosition(wall, s);
        EXPECT_LT(std::sqrt(biomech::nearestOnPolyline(wall, p).distance2), 1e-12) << s;
        EXPECT_NEAR(biomech::arcPositionOnPolyline(wall, p), s, 1e-9) << s;
    }
    EXPECT_LT((biomech::pointAtArcPosition(wall, -1) - wall.front()).norm(), 1e-15);
    EXPECT_LT((biomech::pointAtArcPosition(wall, length + 1) - wall.back()).norm(), 1e-15);
}
