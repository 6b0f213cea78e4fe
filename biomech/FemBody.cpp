#include "glossa/biomech/FemBody.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "glossa/biomech/Hyperelastic.h"

namespace glossa::biomech {
namespace {

constexpr double kGauss = 0.57735026918962576;  // 1/√3
constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};

// ∂N/∂ξ of the bilinear quadrilateral at (ξ, η): rows = nodes, columns = (ξ, η).
Eigen::Matrix<double, 4, 2> shapeDerivatives(double xi, double eta) {
    Eigen::Matrix<double, 4, 2> d;
    for (int a = 0; a < 4; ++a) {
        d(a, 0) = 0.25 * kXi[a] * (1 + eta * kEta[a]);
        d(a, 1) = 0.25 * kEta[a] * (1 + xi * kXi[a]);
    }
    return d;
}

// δF (4: index 2i+J) = Bm · δx (8: index 2a+i).
Eigen::Matrix<double, 4, 8> gradientOperator(const Eigen::Matrix<double, 4, 2>& dN) {
    Eigen::Matrix<double, 4, 8> B = Eigen::Matrix<double, 4, 8>::Zero();
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 2; ++i)
            for (int J = 0; J < 2; ++J) B(2 * i + J, 2 * a + i) = dN(a, J);
    return B;
}

}  // namespace

int sparseSlot(const SparseMatrix& m, int row, int col) {
    const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
    const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
    const int* it = std::lower_bound(begin, end, row);
    if (it == end || *it != row)
        throw std::logic_error("sparse pattern has no entry (" + std::to_string(row) + ", " + std::to_string(col) +
                               ")");
    return static_cast<int>(it - m.innerIndexPtr());
}

namespace {
struct YeohLaw {
    static StressTangent iso(const Matrix2& F, double s, const Material& m, bool t) {
        return yeohIsochoric(F, s * m.c10_pa, s * m.c20_pa, t);
    }
    static StressTangent vol(const Matrix2& F, double s, const Material& m, bool t) {
        return logVolumetric(F, s * m.bulk_pa(), t);
    }
};
struct LinearLaw {
    static StressTangent iso(const Matrix2& F, double s, const Material& m, bool t) {
        return linearDeviatoric(F, s * m.shear_pa(), t);
    }
    static StressTangent vol(const Matrix2& F, double s, const Material& m, bool t) {
        return linearVolumetric(F, s * m.bulk_pa(), t);
    }
};
}  // namespace

FemBody::FemBody(Mesh mesh, Material material) : mesh_(std::move(mesh)), material_(material) {
    material_.validate();
    const int ne = mesh_.elementCount();
    data_.resize(ne);
    stiffening_.assign(ne, 1.0);
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(64 * ne);
    for (int e = 0; e < ne; ++e) {
        Eigen::Matrix<double, 4, 2> X;
        for (int a = 0; a < 4; ++a) X.row(a) = mesh_.nodes_m[mesh_.quads[e][a]].transpose();
        auto point = [&](double xi, double eta, double w) {
            const Eigen::Matrix<double, 4, 2> dxi = shapeDerivatives(xi, eta);
            const Eigen::Matrix2d J0 = X.transpose() * dxi;  // ∂X/∂ξ
            const double det = J0.determinant();
            if (!(det > 0))
                throw std::invalid_argument("element " + std::to_string(e) +
                                            " is inverted or clockwise in the rest mesh");
            return Point{dxi * J0.inverse(), w * det * mesh_.thickness_m};
        };
        for (int g = 0; g < 4; ++g) data_[e].gauss[g] = point(kXi[g] * kGauss, kEta[g] * kGauss, 1.0);
        data_[e].centre = point(0, 0, 4.0);
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c)
                triplets.emplace_back(2 * mesh_.quads[e][r / 2] + r % 2, 2 * mesh_.quads[e][c / 2] + c % 2, 0.0);
    }
    pattern_.resize(dofs(), dofs());
    pattern_.setFromTriplets(triplets.begin(), triplets.end());
    pattern_.makeCompressed();
    for (int e = 0; e < ne; ++e)  // where each element entry lives in the value array
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c) {
                const int row = 2 * mesh_.quads[e][r / 2] + r % 2, col = 2 * mesh_.quads[e][c / 2] + c % 2;
                data_[e].slot[8 * r + c] = sparseSlot(pattern_, row, col);
            }
    // Each element's tangent at rest (unit stiffening): at the stress-free reference the tangent
    // is linear in the moduli, so the rest tangent of any stiffening is Σ_e s_e·K₀,e.
    SparseMatrix k = pattern_;
    Vector f(dofs()), x0 = referencePositions();
    for (int e = 0; e < ne; ++e) {
        for (int i : data_[e].slot) k.valuePtr()[i] = 0;
        f.setZero();
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x0, f, &k, nullptr)
                                                             : element<LinearLaw>(e, x0, f, &k, nullptr);
        if (!ok) throw std::invalid_argument("element " + std::to_string(e) + " is inverted in the rest mesh");
        for (int i = 0; i < 64; ++i) data_[e].rest_tangent[i] = k.valuePtr()[data_[e].slot[i]];
        for (int i : data_[e].slot) k.valuePtr()[i] = 0;
    }
}

bool FemBody::materialTangent(const Vector& x, SparseMatrix& K) const {
    if (K.nonZeros() != pattern_.nonZeros()) K = pattern_;
    std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
    Vector f = Vector::Zero(dofs());
    for (int e = 0; e < mesh_.elementCount(); ++e) {
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x, f, &K, nullptr, true)
                                                             : element<LinearLaw>(e, x, f, &K, nullptr, true);
        if (!ok) return false;
    }
    return true;
}

void FemBody::restTangent(SparseMatrix& K) const {
    if (K.nonZeros() != pattern_.nonZeros()) K = pattern_;
    std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
    double* values = K.valuePtr();
    for (int e = 0; e < mesh_.elementCount(); ++e)
        for (int i = 0; i < 64; ++i) values[data_[e].slot[i]] += stiffening_[e] * data_[e].rest_tangent[i];
}

Vector FemBody::referencePositions() const {
    Vector x(dofs());
    for (int n = 0; n < mesh_.nodeCount(); ++n) x.segment<2>(2 * n) = mesh_.nodes_m[n];
    return x;
}

void FemBody::setStiffening(const std::vector<double>& factor) {
    if (static_cast<int>(factor.size()) != mesh_.elementCount())
        throw std::invalid_argument("one stiffening factor per element");
    stiffening_ = factor;
}

template <class Law>
bool FemBody::element(int e, const Vector& x, Vector& f, SparseMatrix* K, double* energy, bool material_only) const {
    const ElementData& d = data_[e];
    const auto& q = mesh_.quads[e];
    Eigen::Matrix<double, 2, 4> xe;
    for (int a = 0; a < 4; ++a) xe.col(a) = x.segment<2>(2 * q[a]);
    const double s = stiffening_[e];
    Eigen::Matrix<double, 8, 1> fe = Eigen::Matrix<double, 8, 1>::Zero();
    Eigen::Matrix<double, 8, 8> ke = Eigen::Matrix<double, 8, 8>::Zero();
    auto integrate = [&](const Point& p, bool volumetric) {
        const Matrix2 F = xe * p.dN;
        if (!(F.determinant() > 0)) return false;
        const bool tangent = K != nullptr;
        const StressTangent st = volumetric ? Law::vol(F, s, material_, tangent) : Law::iso(F, s, material_, tangent);
        // f_a,i = w·P_iJ·∂N_a/∂X_J; the 4×8 operator B is needed for the tangent only.
        const Eigen::Matrix<double, 2, 4> fa = p.weight * st.P * p.dN.transpose();
        for (int a = 0; a < 4; ++a) fe.segment<2>(2 * a) += fa.col(a);
        if (K) {
            const Eigen::Matrix<double, 4, 8> B = gradientOperator(p.dN);
            if (material_only) {
                // A = A_mat + δ_ik·S_JL: remove the initial-stress part (S = F⁻¹P, the second
                // Piola–Kirchhoff stress; Bathe 1996, §6.2.3), which is indefinite under compression.
                const Matrix2 S = F.inverse() * st.P;
                Tangent a = st.A;
                for (int i = 0; i < 2; ++i)
                    for (int J = 0; J < 2; ++J)
                        for (int L = 0; L < 2; ++L) a(2 * i + J, 2 * i + L) -= S(J, L);
                ke.noalias() += p.weight * B.transpose() * a * B;
            } else {
                ke.noalias() += p.weight * B.transpose() * st.A * B;
            }
        }
        if (energy) *energy += p.weight * st.energy;
        return true;
    };
    for (const Point& p : d.gauss)
        if (!integrate(p, false)) return false;
    if (!integrate(d.centre, true)) return false;
    for (int r = 0; r < 8; ++r) f[2 * q[r / 2] + r % 2] += fe[r];
    if (K) {
        double* values = K->valuePtr();
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c) values[d.slot[8 * r + c]] += ke(r, c);
    }
    return true;
}

bool FemBody::internalForces(const Vector& x, Vector& f, SparseMatrix* K, int* inverted) const {
    f.setZero(dofs());
    if (K) {
        if (K->nonZeros() != pattern_.nonZeros()) *K = pattern_;
        std::fill(K->valuePtr(), K->valuePtr() + K->nonZeros(), 0.0);
    }
    for (int e = 0; e < mesh_.elementCount(); ++e) {
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x, f, K, nullptr)
                                                             : element<LinearLaw>(e, x, f, K, nullptr);
        if (!ok) {
            if (inverted) *inverted = e;
            return false;
        }
    }
    return true;
}

double FemBody::strainEnergy(const Vector& x) const {
    Vector f(dofs());
    f.setZero();
    double energy = 0;
    for (int e = 0; e < mesh_.elementCount(); ++e) {
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x, f, nullptr, &energy)
                                                             : element<LinearLaw>(e, x, f, nullptr, &energy);
        if (!ok) return INFINITY;
    }
    return energy;
}

Vector FemBody::lumpedMass() const {
    // Row-sum lumping: node a gets ρ·∫N_a dV, integrated at the 2×2 Gauss points.
    Vector m = Vector::Zero(dofs());
    for (int e = 0; e < mesh_.elementCount(); ++e)
        for (int g = 0; g < 4; ++g) {
            const auto N = bilinearShape(kXi[g] * kGauss, kEta[g] * kGauss);
            for (int a = 0; a < 4; ++a) {
                const double dm = material_.density_kg_m3 * N[a] * data_[e].gauss[g].weight;
                m[2 * mesh_.quads[e][a]] += dm;
                m[2 * mesh_.quads[e][a] + 1] += dm;
            }
        }
    return m;
}

}  // namespace glossa::biomech
