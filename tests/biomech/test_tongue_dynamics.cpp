// The tongue's dynamics operator: the tissue's viscous forces and material tangent, and the
// bordered Newton system an implicit integrator solves, against independent computations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <random>

#include "ShippedModel.h"
#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/Hyperelastic.h"
#include "glossa/biomech/TongueDynamics.h"

using namespace glossa;
using namespace glossa::biomech;

namespace {

using test::model;

// The tongue's rest mesh stretched, sheared and jittered: a stressed state with J ≠ 1.
Vector deformed(std::mt19937& rng, double jitter_m) {
    std::uniform_real_distribution<double> u(-1, 1);
    Vector x(2 * model().mesh.nodeCount());
    for (int k = 0; k < model().mesh.nodeCount(); ++k) {
        const Eigen::Vector2d p = model().mesh.nodes_m[k];
        x.segment<2>(2 * k) = Eigen::Vector2d(1.04 * p.x() + 0.05 * p.y(), 0.97 * p.y());
    }
    for (int d = 0; d < x.size(); ++d) x[d] += jitter_m * u(rng);
    return x;
}

// K_mat = K − K_σ, the initial-stress part K_σ = Σ w·(∂N_a/∂X·S·∂N_b/∂X)·I with S = F⁻¹P of
// each point, computed here from the stresses alone (selective integration as in FemBody:
// Yeoh at the 2×2 Gauss points, the volumetric law at the centre).
TEST(FemBody, MaterialTangentIsTheTangentWithoutTheInitialStressPart) {
    std::mt19937 rng(3);
    FemBody body(model().mesh, model().material);
    std::vector<double> s(model().mesh.elementCount());
    for (auto& v : s) v = 1 + 3 * std::uniform_real_distribution<double>(0, 1)(rng);
    body.setStiffening(s);
    const Vector x = deformed(rng, 2e-4);
    SparseMatrix K, Kmat;
    Vector f;
    ASSERT_TRUE(body.internalForces(x, f, &K));
    ASSERT_TRUE(body.materialTangent(x, Kmat));
    Eigen::MatrixXd Ksigma = Eigen::MatrixXd::Zero(x.size(), x.size());
    const Material& m = model().material;
    const double g = 0.57735026918962576, xi[4] = {-1, 1, 1, -1}, eta[4] = {-1, -1, 1, 1};
    for (int e = 0; e < model().mesh.elementCount(); ++e) {
        const auto& q = model().mesh.quads[e];
        auto point = [&](double a, double b, double w, bool volumetric) {
            Eigen::Matrix<double, 4, 2> dxi, X, xe;
            for (int n = 0; n < 4; ++n) {
                dxi(n, 0) = 0.25 * xi[n] * (1 + b * eta[n]);
                dxi(n, 1) = 0.25 * eta[n] * (1 + a * xi[n]);
                X.row(n) = model().mesh.nodes_m[q[n]].transpose();
                xe.row(n) = x.segment<2>(2 * q[n]).transpose();
            }
            const Eigen::Matrix2d J0 = X.transpose() * dxi;
            const Eigen::Matrix<double, 4, 2> dN = dxi * J0.inverse();
            const Matrix2 F = xe.transpose() * dN;
            const StressTangent st =
                volumetric ? logVolumetric(F, s[e] * m.bulk_pa()) : yeohIsochoric(F, s[e] * m.c10_pa, s[e] * m.c20_pa);
            const Matrix2 S = F.inverse() * st.P;
            const double weight = w * J0.determinant() * model().mesh.thickness_m;
            for (int a1 = 0; a1 < 4; ++a1)
                for (int b1 = 0; b1 < 4; ++b1) {
                    const double k = weight * dN.row(a1) * S * dN.row(b1).transpose();
                    for (int i = 0; i < 2; ++i) Ksigma(2 * q[a1] + i, 2 * q[b1] + i) += k;
                }
        };
        for (int p = 0; p < 4; ++p) point(xi[p] * g, eta[p] * g, 1.0, false);
        point(0, 0, 4.0, true);
    }
    const Eigen::MatrixXd expected = Eigen::MatrixXd(K) - Ksigma;
    EXPECT_GT(Ksigma.cwiseAbs().maxCoeff(), 1e-3 * expected.cwiseAbs().maxCoeff()) << "the state should be stressed";
    EXPECT_LT((Eigen::MatrixXd(Kmat) - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

// The viscous force of the element pass, integrated as the stress β·A_mat:Ḟ, is β·K_mat(x)·v.
TEST(FemBody, ViscousForceIsTheMaterialTangentTimesTheVelocity) {
    std::mt19937 rng(4);
    FemBody body(model().mesh, model().material);
    const Vector x = deformed(rng, 2e-4);
    Vector v(x.size());
    for (int d = 0; d < v.size(); ++d) v[d] = 0.05 * std::uniform_real_distribution<double>(-1, 1)(rng);
    const double beta = 0.03;
    Vector f_elastic, f_total;
    SparseMatrix Kmat;
    ASSERT_TRUE(body.internalForces(x, f_elastic, nullptr));
    ASSERT_TRUE(body.materialTangent(x, Kmat));
    FemBody::ElementPass pass;
    pass.velocity = &v;
    pass.viscosity_s = beta;
    ASSERT_TRUE(body.internalForces(x, f_total, pass));
    const Vector expected = beta * (Kmat * v);
    EXPECT_GT(expected.norm(), 1e-3 * f_elastic.norm());
    EXPECT_LT((f_total - f_elastic - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

// The bordered Newton matrix, solved with [b₂ + Q·b₁; 0] and δv = c·δx − b₁, solves the full
// Jacobian ∂F/∂y + c·∂F/∂ẏ of the residual, taken by central differences, at a state with
// active, moving fibres and wall contact. The coefficients are lagged (set at this state), so
// the analytic Jacobian is exact there.
TEST(TongueDynamics, BorderedNewtonSystemSolvesTheResidualsJacobian) {
    TongueDynamics dyn(model(), ForceSettings{}, TissueDamping::material, /*lagged=*/true);
    const int n = dyn.unknowns();
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    Vector x = dyn.restPositions(), v = Vector::Zero(x.size());
    for (int d = 0; d < x.size(); ++d) {
        x[d] += 3e-4 * u(rng) + (d % 2 ? 0.0085 : 0.0);  // pushed up against the palate
        v[d] = 0.05 * u(rng);
    }
    std::vector<double> lambda(dyn.forces().muscleNames().size());
    for (auto& l : lambda) l = -0.012 + 0.006 * u(rng);
    std::vector<double> y(2 * n), yp(2 * n);
    dyn.gather(x, y.data());
    dyn.gather(v, y.data() + n);
    for (auto& a : yp) a = u(rng);
    dyn.refreshDamping(dyn.positions(y.data()), dyn.velocities(y.data() + n), lambda);
    const TongueForces::Report rep = dyn.forces().report(dyn.positions(y.data()), dyn.velocities(y.data() + n), lambda);
    ASSERT_GT(rep.contact_force_n, 0) << "the test state should touch the wall";
    ASSERT_GT(*std::max_element(rep.muscle_force_n.begin(), rep.muscle_force_n.end()), 1) << "and have active fibres";
    const double c = 800;  // s⁻¹: a 2.5-ms BDF2 step
    int bad = -1;
    ASSERT_TRUE(dyn.jacobian(y.data(), lambda, c, bad));
    EXPECT_GT(dyn.newtonSize(), n);
    // The full Jacobian by central differences.
    Eigen::MatrixXd J(2 * n, 2 * n);
    std::vector<double> Fp(2 * n), Fm(2 * n);
    for (int k = 0; k < 2 * n; ++k) {
        const double h = k < n ? 1e-8 : 1e-6;
        std::vector<double> y1 = y, p1 = yp;
        y1[k] += h;
        p1[k] += c * h;  // along e_k: ∂F/∂y + c·∂F/∂ẏ
        ASSERT_TRUE(dyn.residual(y1.data(), p1.data(), lambda, Fp.data(), bad));
        y1[k] -= 2 * h;
        p1[k] -= 2 * c * h;
        ASSERT_TRUE(dyn.residual(y1.data(), p1.data(), lambda, Fm.data(), bad));
        for (int r = 0; r < 2 * n; ++r) J(r, k) = (Fp[r] - Fm[r]) / (2 * h);
    }
    Eigen::VectorXd b(2 * n);
    for (int k = 0; k < 2 * n; ++k) b[k] = u(rng);
    const Eigen::VectorXd expected = J.partialPivLu().solve(b);
    // The reduced solve.
    std::vector<double> rhs(dyn.newtonSize(), 0.0), qb(n);
    dyn.qTimes(b.data(), qb.data());
    for (int k = 0; k < n; ++k) rhs[k] = b[n + k] + qb[k];
    Eigen::SparseLU<SparseMatrix> lu(dyn.newtonMatrix());
    ASSERT_EQ(lu.info(), Eigen::Success);
    const Eigen::VectorXd z = lu.solve(Eigen::Map<Eigen::VectorXd>(rhs.data(), rhs.size()));
    Eigen::VectorXd got(2 * n);
    for (int k = 0; k < n; ++k) {
        got[k] = z[k];
        got[n + k] = c * z[k] - b[k];
    }
    EXPECT_LT((got - expected).norm(), 1e-5 * expected.norm());
}

}  // namespace
