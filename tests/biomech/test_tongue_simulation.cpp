// The tongue in motion (its muscles' movements, speeds and contact) and the derivatives of its
// forces.
#include <gtest/gtest.h>

#include <random>

#include "ShippedModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"

using namespace glossa;
using namespace glossa::biomech;

namespace {

using test::model;

// ∂f/∂x and ∂f/∂v of muscles (active, shortening and lengthening), hyoid springs and contact,
// against central differences, in a state pushed 8.5 mm up into the palate (some contact).
// Sets the state's contact force.
void expectJacobianMatchesFiniteDifferences(const ForceSettings& settings, double& contact_force_n) {
    TongueForces forces(model(), settings);
    std::vector<Eigen::Triplet<double>> entries;
    forces.patternEntries(entries);
    const int n = 2 * model().mesh.nodeCount();
    SparseMatrix P(n, n);
    P.setFromTriplets(entries.begin(), entries.end());
    P.makeCompressed();
    forces.bindPattern(P);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    Vector x(n), v(n);
    for (int k = 0; k < model().mesh.nodeCount(); ++k) {
        x.segment<2>(2 * k) = model().mesh.nodes_m[k] + Eigen::Vector2d(0.0, 0.0085);  // pushed up: some contact
        v.segment<2>(2 * k) = Eigen::Vector2d(u(rng), u(rng)) * 0.02;
    }
    for (int d = 0; d < n; ++d) x[d] += 0.0005 * u(rng);
    std::vector<double> lambda(forces.muscleNames().size());
    for (auto& l : lambda) l = -0.012 + 0.006 * u(rng);
    Vector f = Vector::Zero(n);
    TongueForces::Derivatives d{P, P, {}};
    forces.add(x, v, lambda, f, d);
    const TongueForces::Report rep = forces.report(x, v, lambda);
    const SparseMatrix& Kx = d.dfdx;
    const SparseMatrix& Kv = d.dfdv;
    const std::vector<TongueForces::RankOne>& low_rank = d.low_rank;
    ASSERT_GT(rep.contact_force_n, 0) << "the test state should touch the wall";
    ASSERT_FALSE(low_rank.empty()) << "the test state should have active fibres";
    Eigen::MatrixXd Dx(Kx), Dv(Kv);  // sparse part + Σ −g·(∂F/∂x)ᵀ, −g·(∂F/∂v)ᵀ
    for (const auto& r1 : low_rank)
        for (size_t a = 0; a < r1.dofs.size(); ++a)
            for (size_t b = 0; b < r1.dofs.size(); ++b) {
                Dx(r1.dofs[a], r1.dofs[b]) -= r1.g[a] * r1.dFdx[b];
                Dv(r1.dofs[a], r1.dofs[b]) -= r1.g[a] * r1.dFdv[b];
            }
    const double h = 1e-8;
    double worst_x = 0, worst_v = 0;
    for (int c = 0; c < n; ++c) {
        Vector xp = x, xm = x, vp = v, vm = v, fp = Vector::Zero(n), fm = Vector::Zero(n), gp = Vector::Zero(n),
               gm = Vector::Zero(n);
        xp[c] += h;
        xm[c] -= h;
        vp[c] += h;
        vm[c] -= h;
        forces.add(xp, v, lambda, fp);
        forces.add(xm, v, lambda, fm);
        forces.add(x, vp, lambda, gp);
        forces.add(x, vm, lambda, gm);
        worst_x = std::max(worst_x, (Dx.col(c) - (fp - fm) / (2 * h)).cwiseAbs().maxCoeff());
        worst_v = std::max(worst_v, (Dv.col(c) - (gp - gm) / (2 * h)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_x, 1e-5 * Dx.cwiseAbs().maxCoeff());
    EXPECT_LT(worst_v, 1e-5 * std::max(1.0, Dv.cwiseAbs().maxCoeff()));
    contact_force_n = rep.contact_force_n;
}

TEST(TongueForces, JacobianMatchesFiniteDifferences) {
    double contact_n = 0;
    expectJacobianMatchesFiniteDifferences(ForceSettings{}, contact_n);
}

// The same with contact at the surface curve's points between nodes (WallContact.h), in a state
// where such points do touch: the first and second derivatives of the curve in its nodes.
TEST(TongueForces, CurveContactJacobianMatchesFiniteDifferences) {
    ForceSettings curve, nodes;
    curve.contact.surface = ContactSurface::curve;
    nodes.contact.surface = ContactSurface::nodes;
    double with_curve = 0, nodes_only = 0;
    expectJacobianMatchesFiniteDifferences(curve, with_curve);
    expectJacobianMatchesFiniteDifferences(nodes, nodes_only);
    EXPECT_GT(with_curve, 1.5 * nodes_only) << "the state should press curve points between nodes";
}

// A fibre may pull the node it runs through onto its own bony insertion (HG does in /a/): at
// zero segment length the force has no direction, and if it flips with a µm displacement Newton
// cannot settle. With the smoothed segment length the force on the node fades continuously.
TEST(TongueForces, FibreForceIsContinuousWhereANodeReachesTheInsertion) {
    const TongueModel& m = model();
    TongueForces forces(m, ForceSettings{});
    int tested = 0;
    for (size_t mi = 0; mi < m.muscles.size(); ++mi)
        for (const auto& fiber : m.muscles[mi].fibers) {
            const auto& pts = fiber.points;
            const size_t last = pts.size() - 1;
            if (pts[last].kind != FiberPoint::Kind::fixed || pts[last - 1].kind != FiberPoint::Kind::embedded) continue;
            const auto N = bilinearShape(pts[last - 1].xi, pts[last - 1].eta);
            const int corner = static_cast<int>(std::max_element(N.begin(), N.end()) - N.begin());
            if (N[corner] < 1 - 1e-9) continue;  // the point must be a mesh node
            const int node = m.mesh.quads[pts[last - 1].element][corner];
            std::vector<double> lambda(forces.muscleNames().size(), 0.0);
            lambda[mi] = -0.03;  // strongly active, as in /a/
            Eigen::Vector2d f_side[2];
            for (int side = 0; side < 2; ++side) {
                Vector x(2 * m.mesh.nodeCount()), v = Vector::Zero(2 * m.mesh.nodeCount()), f = Vector::Zero(x.size());
                for (int k = 0; k < m.mesh.nodeCount(); ++k) x.segment<2>(2 * k) = m.mesh.nodes_m[k];
                x.segment<2>(2 * node) = pts[last].fixed_m + Eigen::Vector2d(side ? 1e-6 : -1e-6, 0);
                forces.add(x, v, lambda, f);
                ASSERT_TRUE(f.allFinite());
                f_side[side] = f.segment<2>(2 * node);
            }
            // 2 µm across the insertion: the force on the node may change by ≈ F·2 µm/ε, not flip.
            const double fmax = m.muscles[mi].max_force_n;
            EXPECT_LT((f_side[1] - f_side[0]).norm(), 0.01 * fmax) << m.muscles[mi].name << " node " << node;
            ++tested;
        }
    ASSERT_GT(tested, 0) << "the shipped model has fibres that end at a node beside their insertion";
}

struct Motion {
    std::vector<TongueFrame> frames;
    TongueSurface surface;
};

Motion simulate(const MotorCommands& c, double t_end) {
    TongueSimulation sim(model(), SimulationSettings{});
    return {sim.run(c, 0, t_end), findTongueSurface(model().mesh)};
}

// The default tolerance against 1/100 of it, on a movement into a velar closure and out to /a/
// (GGP + STY press the velum with strong co-contraction, then HG + IL pull the tongue away):
// every surface node within 0.1 mm at every frame.
TEST(TongueSimulation, DefaultToleranceIsWithinATenthOfAMillimetreOfATightRun) {
    MotorCommands c;
    c.muscles = {"GGP", "STY", "HG", "IL"};
    c.time_s = {0, 0.08, 0.25, 0.33, 0.5};
    c.offset_m = {
        {0, 0, 0, 0}, {-0.015, -0.060, 0, 0}, {-0.015, -0.060, 0, 0}, {0, 0, -0.03, -0.033}, {0, 0, -0.03, -0.033}};
    SimulationSettings tight;
    tight.tolerance_m = SimulationSettings{}.tolerance_m / 100;
    const auto fa = TongueSimulation(model(), SimulationSettings{}).run(c, 0, 0.5);
    const auto fr = TongueSimulation(model(), tight).run(c, 0, 0.5);
    ASSERT_EQ(fa.size(), fr.size());
    const TongueSurface surface = findTongueSurface(model().mesh);
    double err = 0, contact = 0;
    for (size_t k = 0; k < fr.size(); ++k) {
        contact = std::max(contact, fr[k].contact_force_n);
        for (int n : surface.contour) err = std::max(err, (fa[k].x[n] - fr[k].x[n]).norm());
    }
    ASSERT_GT(contact, 0.5) << "the test movement should press the velum";
    EXPECT_LT(err, 1e-4) << "largest surface node distance from the tight run, m";
    RecordProperty("error_um", std::to_string(err * 1e6));
}

// Criterion 3: with no command, rest is an equilibrium (drift < 0.1 mm over 1 s).
TEST(TongueSimulation, RestIsAnEquilibrium) {
    const Motion r = simulate(MotorCommands{}, 1.0);
    double drift = 0;
    for (const auto& f : r.frames)
        for (int k = 0; k < model().mesh.nodeCount(); ++k) drift = std::max(drift, (f.x[k] - r.frames[0].x[k]).norm());
    EXPECT_LT(drift, 1e-4);
}

struct Expect {
    const char* muscle;
    int landmark;
    int axis;
    double sign;
};  // landmark 0 TT 1 TB 2 TD 3 TR

// Criterion 2: each muscle alone, −15 mm reached at 50 ms and held 0.5 s, moves its landmarks
// by more than 1 mm the way anatomy says; it settles within 0.3 s; area within 2 %;
// penetration ≤ 0.5 mm; no element inverts (the run would throw).
TEST(TongueMuscles, EachMuscleMovesTheTongueAsAnatomySays) {
    const std::vector<std::vector<Expect>> expectations = {
        {{"GGP", 3, 0, +1}, {"GGP", 2, 1, +1}},  // root forward, dorsum up
        {{"GGA", 1, 1, -1}},                     // blade down
        {{"STY", 2, 0, -1}, {"STY", 2, 1, +1}},  // dorsum back and up
        {{"HG", 2, 0, -1}, {"HG", 2, 1, -1}},    // dorsum back and down
        {{"SL", 0, 1, +1}},                      // tip up
        {{"IL", 0, 1, -1}},                      // tip down
        {{"VERT", 1, 1, -1}}};                   // blade down (flattened)
    const double area0 = model().mesh.area(model().mesh.nodes_m);
    for (const auto& group : expectations) {
        MotorCommands c;
        c.muscles = {group[0].muscle};
        c.time_s = {0, 0.05, 0.55};
        c.offset_m = {{0}, {-0.015}, {-0.015}};
        const Motion r = simulate(c, 0.55);
        const auto& first = r.frames.front();
        const auto& last = r.frames.back();
        for (const Expect& e : group) {
            const int node = r.surface.landmarks[e.landmark];
            const double moved = e.sign * (last.x[node][e.axis] - first.x[node][e.axis]);
            EXPECT_GT(moved, 0.001) << e.muscle << " " << TongueSurface::kLandmarkNames[e.landmark]
                                    << (e.axis ? " y" : " x");
        }
        double unsettled = 0, worst_area = 0, worst_pen = 0;
        for (const auto& f : r.frames) {
            worst_area = std::max(worst_area, std::abs(model().mesh.area(f.x) / area0 - 1));
            worst_pen = std::max(worst_pen, f.penetration_m);
            if (f.time_s >= 0.35 - 1e-9)  // 0.3 s after the command reached its target
                for (int l : r.surface.landmarks) unsettled = std::max(unsettled, (f.x[l] - last.x[l]).norm());
        }
        EXPECT_LT(unsettled, 2e-4) << group[0].muscle << ": still moving after 0.3 s";
        EXPECT_LT(worst_area, 0.02) << group[0].muscle;
        EXPECT_LE(worst_pen, 5e-4) << group[0].muscle;
    }
}

}  // namespace
