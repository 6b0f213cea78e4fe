// FEM verification: tangents against finite differences, patch test,
// rigid rotation, Euler–Bernoulli cantilever, locking-free bending at ν = 0.49, area of a
// compressed quasi-incompressible block, observed convergence order.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/Hyperelastic.h"
#include "glossa/biomech/StaticSolver.h"

using namespace glossa::biomech;

namespace {

Matrix2 randomF(std::mt19937& rng, double amount) {
    std::uniform_real_distribution<double> u(-amount, amount);
    Matrix2 F = Matrix2::Identity();
    for (int i = 0; i < 4; ++i) F(i / 2, i % 2) += u(rng);
    return F;
}

// A = ∂P/∂F and P = ∂W/∂F against central differences, for every law.
TEST(Hyperelastic, StressAndTangentMatchFiniteDifferences) {
    std::mt19937 rng(1);
    using Law = StressTangent (*)(const Matrix2&, double);
    const std::vector<std::pair<const char*, Law>> laws = {
        {"yeoh", [](const Matrix2& F, double) { return yeohIsochoric(F, 1037, 486); }},
        {"logvol", [](const Matrix2& F, double) { return logVolumetric(F, 5e4); }},
        {"lindev", [](const Matrix2& F, double) { return linearDeviatoric(F, 2000); }},
        {"linvol", [](const Matrix2& F, double) { return linearVolumetric(F, 5e4); }},
        {"fibreshear", [](const Matrix2& F, double) { return fibreShear(F, Eigen::Vector2d(0.6, 0.8), 1500); }}};
    for (const auto& [name, law] : laws)
        for (int trial = 0; trial < 5; ++trial) {
            const Matrix2 F = randomF(rng, 0.3);
            const StressTangent st = law(F, 0);
            const double h = 1e-6;
            for (int c = 0; c < 4; ++c) {
                Matrix2 Fp = F, Fm = F;
                Fp(c / 2, c % 2) += h;
                Fm(c / 2, c % 2) -= h;
                const StressTangent p = law(Fp, 0), m = law(Fm, 0);
                EXPECT_NEAR(st.P(c / 2, c % 2), (p.energy - m.energy) / (2 * h), 1e-5 * (1 + st.P.norm())) << name;
                const Matrix2 dP = (p.P - m.P) / (2 * h);
                for (int r = 0; r < 4; ++r)
                    EXPECT_NEAR(st.A(r, c), dP(r / 2, r % 2), 1e-5 * (1 + st.A.norm()))
                        << name << " A(" << r << "," << c << ")";
            }
        }
}

// The fibre-shear term stiffens shear along the fibre only: a small shear γ of the planes that
// contain the fibre costs G·γ² (either way round), any stretch along or across it nothing.
TEST(Hyperelastic, FibreShearResistsShearAlongTheFibreOnly) {
    const double G = 1500, th = 0.7;
    const Eigen::Vector2d a(std::cos(th), std::sin(th)), b(-std::sin(th), std::cos(th));
    for (double gamma : {1e-3, -2e-3}) {
        const Matrix2 slide = Matrix2::Identity() + gamma * a * b.transpose();  // moves along a, varying across
        const Matrix2 tilt = Matrix2::Identity() + gamma * b * a.transpose();   // moves across, varying along
        EXPECT_NEAR(fibreShear(slide, a, G).energy, G * gamma * gamma, 1e-3 * G * gamma * gamma);
        EXPECT_NEAR(fibreShear(tilt, a, G).energy, G * gamma * gamma, 1e-2 * G * gamma * gamma);
    }
    for (double stretch : {0.7, 1.3}) {
        const Matrix2 along = Matrix2::Identity() + (stretch - 1) * a * a.transpose();
        const Matrix2 across = Matrix2::Identity() + (stretch - 1) * b * b.transpose();
        const Matrix2 both = along * (Matrix2::Identity() + (1 / stretch - 1) * b * b.transpose());
        for (const Matrix2& F : {along, across, both}) {
            const StressTangent st = fibreShear(F, a, G);
            EXPECT_NEAR(st.energy, 0, 1e-9 * G);
            EXPECT_NEAR(st.P.norm(), 0, 1e-9 * G);
        }
    }
    // A rigid rotation of a sheared state changes nothing (objectivity).
    const Matrix2 F = Matrix2::Identity() + 0.2 * a * b.transpose();
    const Matrix2 R = Eigen::Rotation2Dd(1.1).toRotationMatrix();
    EXPECT_NEAR(fibreShear(R * F, a, G).energy, fibreShear(F, a, G).energy, 1e-9 * G);
}

Mesh distortedPatch() {  // 2×2 elements with the middle node moved off-centre
    Mesh m = Mesh::rectangle(0.02, 0.02, 2, 2, 0.01);
    m.nodes_m[4] += Eigen::Vector2d(0.0023, -0.0017);
    m.nodes_m[1] += Eigen::Vector2d(0.001, 0.0);
    return m;
}

// The global tangent is the derivative of the assembled internal forces.
TEST(FemBody, TangentMatchesFiniteDifferences) {
    for (auto law : {Material::Law::yeoh, Material::Law::linear}) {
        Material mat;
        mat.law = law;
        FemBody body(distortedPatch(), mat);
        body.setStiffening({1.0, 2.5, 1.0, 4.0});
        std::mt19937 rng(2);
        std::uniform_real_distribution<double> u(-0.002, 0.002);
        Vector x = body.referencePositions();
        for (int d = 0; d < x.size(); ++d) x[d] += u(rng);
        Vector f, fp, fm;
        SparseMatrix K;
        ASSERT_TRUE(body.internalForces(x, f, &K));
        const Eigen::MatrixXd Kd(K);
        const double h = 1e-8;
        for (int c = 0; c < body.dofs(); ++c) {
            Vector xp = x, xm = x;
            xp[c] += h;
            xm[c] -= h;
            body.internalForces(xp, fp, nullptr);
            body.internalForces(xm, fm, nullptr);
            const Vector col = (fp - fm) / (2 * h);
            EXPECT_LT((Kd.col(c) - col).norm(), 1e-6 * (1 + Kd.norm())) << "column " << c;
        }
    }
}

TEST(FemBody, LargeRigidRotationGivesNoStress) {
    FemBody body(distortedPatch(), Material{});
    const double th = 1.1;  // 63°
    Eigen::Matrix2d R;
    R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    Vector x = body.referencePositions();
    for (int n = 0; n < body.mesh().nodeCount(); ++n)
        x.segment<2>(2 * n) = R * x.segment<2>(2 * n) + Eigen::Vector2d(0.05, -0.03);
    Vector f;
    ASSERT_TRUE(body.internalForces(x, f, nullptr));
    const double force_scale = body.material().shear_pa() * 0.02 * 0.01;  // μ·L·t
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-10 * force_scale);
    EXPECT_LT(std::abs(body.strainEnergy(x)), 1e-12);
}

// Boundary nodes on a homogeneous deformation x = F·X + c: the interior node must land on it.
TEST(FemBody, PatchTestReproducesHomogeneousDeformation) {
    for (auto law : {Material::Law::yeoh, Material::Law::linear}) {
        Material mat;
        mat.law = law;
        FemBody body(distortedPatch(), mat);
        Eigen::Matrix2d F;
        F << 1.12, 0.07, -0.04, 0.93;
        Vector x = body.referencePositions();
        std::vector<bool> fixed(body.dofs(), true);
        fixed[8] = fixed[9] = false;  // node 4, the interior one
        for (int n = 0; n < 9; ++n) x.segment<2>(2 * n) = F * body.mesh().nodes_m[n] + Eigen::Vector2d(0.003, 0.001);
        const Eigen::Vector2d exact = x.segment<2>(8);
        x.segment<2>(8) += Eigen::Vector2d(0.0015, -0.001);
        const StaticResult r = solveStatic(body, fixed, Vector::Zero(body.dofs()), x);
        ASSERT_TRUE(r.converged);
        EXPECT_LT((x.segment<2>(8) - exact).norm(), 1e-9);
    }
}

// A cantilever (plane strain) clamped at x = 0 with a shear force P at the tip.
double tipDeflection(const Material& mat, double L, double h, int nx, int ny, double P) {
    FemBody body(Mesh::rectangle(L, h, nx, ny, 0.01), mat);
    std::vector<bool> fixed(body.dofs(), false);
    Vector f_ext = Vector::Zero(body.dofs());
    for (int j = 0; j <= ny; ++j) {
        const int clamp = j * (nx + 1), tip = j * (nx + 1) + nx;
        fixed[2 * clamp] = fixed[2 * clamp + 1] = true;
        f_ext[2 * tip + 1] = -P / ny * ((j == 0 || j == ny) ? 0.5 : 1.0);  // uniform edge traction
    }
    Vector x = body.referencePositions();
    StaticSettings ns;
    ns.load_steps = 2;
    EXPECT_TRUE(solveStatic(body, fixed, f_ext, x, ns).converged);
    double dy = 0;
    for (int j = 0; j <= ny; ++j) dy += x[2 * (j * (nx + 1) + nx) + 1] - body.mesh().nodes_m[j * (nx + 1) + nx].y();
    return -dy / (ny + 1);
}

double eulerBernoulli(double E_plane, double L, double h, double t, double P) {
    return P * L * L * L / (3 * E_plane * t * h * h * h / 12);
}

TEST(FemBody, SmallLoadCantileverMatchesEulerBernoulli) {
    Material mat;
    mat.law = Material::Law::linear;
    mat.poisson = 0.3;
    mat.youngs_pa = 1e5;
    const double L = 0.2, h = 0.01, P = 1e-4;  // slender (L/h = 20), tiny deflection
    const double E_plane = mat.youngs_pa / (1 - mat.poisson * mat.poisson);
    const double exact = eulerBernoulli(E_plane, L, h, 0.01, P);
    const double fe = tipDeflection(mat, L, h, 160, 8, P);
    EXPECT_NEAR(fe, exact, 0.03 * exact) << "FE " << fe << " m, Euler–Bernoulli " << exact << " m";
}

// ν = 0.49 with the hyperelastic tongue law: selective reduced integration must not lock.
TEST(FemBody, NearlyIncompressibleBeamDoesNotLock) {
    Material mat;  // Yeoh, ν = 0.49
    const double mu = mat.shear_pa(), nu = mat.poisson, E = 2 * mu * (1 + nu);
    const double L = 0.2, h = 0.01, P = 1e-6;
    const double exact = eulerBernoulli(E / (1 - nu * nu), L, h, 0.01, P);
    const double fe = tipDeflection(mat, L, h, 80, 4, P);
    EXPECT_NEAR(fe, exact, 0.10 * exact) << "FE " << fe << " m, Euler–Bernoulli " << exact << " m";
}

// Q4 displacements converge at second order: the error of the tip deflection (against a
// Richardson estimate of the converged value) falls ≈ 4× per halving of the element size.
TEST(FemBody, CantileverConvergesAtSecondOrder) {
    Material mat;
    mat.law = Material::Law::linear;
    mat.poisson = 0.3;
    mat.youngs_pa = 1e5;
    const double d1 = tipDeflection(mat, 0.1, 0.01, 20, 2, 1e-4);
    const double d2 = tipDeflection(mat, 0.1, 0.01, 40, 4, 1e-4);
    const double d3 = tipDeflection(mat, 0.1, 0.01, 80, 8, 1e-4);
    const double order = std::log2((d2 - d1) / (d3 - d2));
    EXPECT_GT(order, 1.7);
    EXPECT_LT(order, 2.3);
}

// A block of tongue tissue squeezed by 10 % (plane strain, ν = 0.49): area within 1 %. (The
// material itself is not exactly incompressible: the small-strain plane-strain estimate of the
// area change is ε(1−2ν)/(1−ν) = −0.39 % at 10 %, −0.78 % at 20 %; at 20 % glossa gives −1.12 %.)
TEST(FemBody, CompressedBlockKeepsItsArea) {
    FemBody body(Mesh::rectangle(0.02, 0.02, 8, 8, 0.01), Material{});
    const double a0 = body.mesh().area(body.mesh().nodes_m);
    std::vector<bool> fixed(body.dofs(), false);
    Vector x = body.referencePositions();
    for (int i = 0; i <= 8; ++i) {
        fixed[2 * i + 1] = true;         // bottom: y fixed, x free
        fixed[2 * (72 + i) + 1] = true;  // top: y prescribed
    }
    fixed[0] = true;  // one x fixed (no rigid sliding)
    for (int step = 1; step <= 10; ++step) {
        // Displacement control: scale the previous solution to the new height (a predictor that
        // keeps Newton in its basin), the top row then holds exactly the prescribed height.
        const double target = 0.02 * (1 - 0.01 * step), current = x[2 * 72 + 1];
        for (int n = 0; n < body.mesh().nodeCount(); ++n) x[2 * n + 1] *= target / current;
        ASSERT_TRUE(solveStatic(body, fixed, Vector::Zero(body.dofs()), x).converged) << step;
    }
    std::vector<Eigen::Vector2d> pos(body.mesh().nodeCount());
    for (int n = 0; n < body.mesh().nodeCount(); ++n) pos[n] = x.segment<2>(2 * n);
    EXPECT_NEAR(body.mesh().area(pos), a0, 0.01 * a0)
        << "area change " << 100 * (body.mesh().area(pos) / a0 - 1) << " %";
    EXPECT_GT(x[2 * 8] - 0.02, 0.0015);  // and it bulged sideways (≈ 10 %)
}

}  // namespace
