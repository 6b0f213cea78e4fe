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
    ElementPass tangent;
    tangent.tangent = &k;
    for (int e = 0; e < ne; ++e) {
        for (int i : data_[e].slot) k.valuePtr()[i] = 0;
        f.setZero();
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x0, f, tangent, nullptr)
                                                             : element<LinearLaw>(e, x0, f, tangent, nullptr);
        if (!ok) throw std::invalid_argument("element " + std::to_string(e) + " is inverted in the rest mesh");
        for (int i = 0; i < 64; ++i) data_[e].rest_tangent[i] = k.valuePtr()[data_[e].slot[i]];
        for (int i : data_[e].slot) k.valuePtr()[i] = 0;
    }
}

bool FemBody::materialTangent(const Vector& x, SparseMatrix& K) const {
    Vector f;
    ElementPass pass;
    pass.material_tangent = &K;
    return elements(x, f, pass, nullptr, nullptr);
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

void FemBody::setVolumetricStiffening(const std::vector<double>& factor) {
    if (!factor.empty() && static_cast<int>(factor.size()) != mesh_.elementCount())
        throw std::invalid_argument("one volumetric stiffening factor per element");
    volumetric_stiffening_ = factor;
}

void FemBody::swapFibreShear(std::vector<std::vector<FibreShear>>& per_element) {
    if (static_cast<int>(per_element.size()) != mesh_.elementCount())
        throw std::invalid_argument("one list of fibre shears per element");
    fibre_shear_.swap(per_element);
}

namespace {

// The material part of a tangent, A_mat = A − δ_ik·S_JL (S = F⁻¹P, the second Piola–Kirchhoff
// stress; Bathe 1996, §6.2.3): the initial-stress part removed, which is indefinite under
// compression. Index 2i+J as in Hyperelastic.h.
Tangent materialPart(const Tangent& A, const Matrix2& F, const Matrix2& P) {
    const Matrix2 S = F.inverse() * P;
    Tangent a = A;
    for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J)
            for (int L = 0; L < 2; ++L) a(2 * i + J, 2 * i + L) -= S(J, L);
    return a;
}

// A:Ḟ, the stress rate of a deformation rate: (A:Ḟ)_iJ = Σ_kL A_(iJ)(kL)·Ḟ_kL.
Matrix2 contract(const Tangent& A, const Matrix2& Fdot) {
    Matrix2 out;
    for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J) {
            double s = 0;
            for (int k = 0; k < 2; ++k)
                for (int L = 0; L < 2; ++L) s += A(2 * i + J, 2 * k + L) * Fdot(k, L);
            out(i, J) = s;
        }
    return out;
}

// ke += w·Bᵀ·A·B with B the gradient operator (δF_iJ = Σ_a ∂N_a/∂X_J·δx_a,i), exploiting its
// structure: T = A·B (4×8), then ke_(2a+i),c = Σ_J ∂N_a/∂X_J·T_(2i+J),c.
void addGradientProduct(const Eigen::Matrix<double, 4, 2>& dN, const Tangent& A, double w,
                        Eigen::Matrix<double, 8, 8>& ke) {
    Eigen::Matrix<double, 4, 8> T;
    for (int r = 0; r < 4; ++r)
        for (int b = 0; b < 4; ++b)
            for (int k = 0; k < 2; ++k) T(r, 2 * b + k) = A(r, 2 * k) * dN(b, 0) + A(r, 2 * k + 1) * dN(b, 1);
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 2; ++i) ke.row(2 * a + i) += w * (dN(a, 0) * T.row(2 * i) + dN(a, 1) * T.row(2 * i + 1));
}

}  // namespace

template <class Law>
bool FemBody::element(int e, const Vector& x, Vector& f, const ElementPass& pass, double* energy) const {
    const ElementData& d = data_[e];
    const auto& q = mesh_.quads[e];
    const bool viscous = pass.velocity && pass.viscosity_s > 0;
    const bool needs_tangent = pass.tangent || pass.material_tangent || viscous;
    Eigen::Matrix<double, 2, 4> xe, ve = Eigen::Matrix<double, 2, 4>::Zero();
    for (int a = 0; a < 4; ++a) xe.col(a) = x.segment<2>(2 * q[a]);
    if (viscous)
        for (int a = 0; a < 4; ++a) ve.col(a) = pass.velocity->segment<2>(2 * q[a]);
    const double s = stiffening_[e], s_vol = volumetric_stiffening_.empty() ? s : volumetric_stiffening_[e];
    Eigen::Matrix<double, 8, 1> fe = Eigen::Matrix<double, 8, 1>::Zero();
    Eigen::Matrix<double, 8, 8> ke = Eigen::Matrix<double, 8, 8>::Zero(), kme = Eigen::Matrix<double, 8, 8>::Zero();
    auto integrate = [&](const Point& p, bool volumetric) {
        const Matrix2 F = xe * p.dN;
        if (!(F.determinant() > 0)) return false;
        StressTangent st =
            volumetric ? Law::vol(F, s_vol, material_, needs_tangent) : Law::iso(F, s, material_, needs_tangent);
        const bool damped = viscous || pass.material_tangent;
        Tangent amat = damped ? materialPart(st.A, F, st.P) : Tangent::Zero();
        if (!volumetric && !fibre_shear_.empty())
            for (const FibreShear& fs : fibre_shear_[e]) {
                // Its tangent only for the stiffness matrix: its damping is the modulus at rest below.
                const StressTangent a = fibreShear(F, fs.direction, fs.shear_pa, pass.tangent != nullptr);
                st.P += a.P;
                st.A += a.A;
                st.energy += a.energy;
                // Its damping: the fibre shear's modulus at rest, 4G·Z⊗Z (Z = (a⊗b + b⊗a)/√2, b ⟂ a),
                // pushed forward (A = 4G·(F·Z)⊗(F·Z)): positive, where the material part of its
                // large-strain tangent is not (I₅/I₄² is not a convex invariant), and a Kelvin–Voigt
                // stress on an indefinite tangent is a negative viscosity (it stalled IDA).
                if (damped) {
                    const Eigen::Vector2d b(-fs.direction.y(), fs.direction.x());
                    const Matrix2 FZ =
                        F * (fs.direction * b.transpose() + b * fs.direction.transpose()) / std::sqrt(2.0);
                    const Eigen::Vector4d z(FZ(0, 0), FZ(0, 1), FZ(1, 0), FZ(1, 1));
                    amat += 4 * fs.shear_pa * z * z.transpose();
                }
            }
        Matrix2 P = st.P;
        if (damped) {
            // The viscous stress β·A_mat:Ḟ, Ḟ = v_e·∂N/∂X: its nodal forces are β·K_mat·v.
            if (viscous) P += pass.viscosity_s * contract(amat, ve * p.dN);
            if (pass.material_tangent) addGradientProduct(p.dN, amat, p.weight, kme);
        }
        if (pass.tangent) addGradientProduct(p.dN, st.A, p.weight, ke);
        // f_a,i = w·P_iJ·∂N_a/∂X_J.
        const Eigen::Matrix<double, 2, 4> fa = p.weight * P * p.dN.transpose();
        for (int a = 0; a < 4; ++a) fe.segment<2>(2 * a) += fa.col(a);
        if (energy) *energy += p.weight * st.energy;
        return true;
    };
    for (const Point& p : d.gauss)
        if (!integrate(p, false)) return false;
    if (!integrate(d.centre, true)) return false;
    for (int r = 0; r < 8; ++r) f[2 * q[r / 2] + r % 2] += fe[r];
    auto scatter = [&](SparseMatrix* K, const Eigen::Matrix<double, 8, 8>& m) {
        if (!K) return;
        double* values = K->valuePtr();
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c) values[d.slot[8 * r + c]] += m(r, c);
    };
    scatter(pass.tangent, ke);
    scatter(pass.material_tangent, kme);
    return true;
}

bool FemBody::elements(const Vector& x, Vector& f, const ElementPass& pass, double* energy, int* inverted) const {
    f.setZero(dofs());
    for (SparseMatrix* K : {pass.tangent, pass.material_tangent})
        if (K) {
            if (K->nonZeros() != pattern_.nonZeros()) *K = pattern_;
            std::fill(K->valuePtr(), K->valuePtr() + K->nonZeros(), 0.0);
        }
    for (int e = 0; e < mesh_.elementCount(); ++e) {
        const bool ok = material_.law == Material::Law::yeoh ? element<YeohLaw>(e, x, f, pass, energy)
                                                             : element<LinearLaw>(e, x, f, pass, energy);
        if (!ok) {
            if (inverted) *inverted = e;
            return false;
        }
    }
    return true;
}

bool FemBody::internalForces(const Vector& x, Vector& f, const ElementPass& pass, int* inverted) const {
    return elements(x, f, pass, nullptr, inverted);
}

double FemBody::strainEnergy(const Vector& x) const {
    Vector f;
    double energy = 0;
    return elements(x, f, ElementPass{}, &energy, nullptr) ? energy : INFINITY;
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
