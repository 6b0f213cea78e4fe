#include "glossa/biomech/Hyperelastic.h"

#include <cmath>

namespace glossa::biomech {
namespace {

inline int ij(int i, int J) { return 2 * i + J; }

}  // namespace

StressTangent yeohIsochoric(const Matrix2& F, double c10, double c20, bool tangent) {
    StressTangent out;
    const double J = F.determinant();
    const Matrix2 FiT = F.inverse().transpose();
    const double I1 = F.squaredNorm() + 1.0;
    const double Jm23 = 1.0 / std::cbrt(J * J);  // J^(−2/3); cbrt is ≈ 3× cheaper than pow
    const double Ib = Jm23 * I1;
    const Matrix2 g = Jm23 * (2.0 * F - (2.0 / 3.0) * I1 * FiT);  // ∂Ī₁/∂F
    const double W1 = c10 + 2 * c20 * (Ib - 3), W2 = 2 * c20;
    out.energy = c10 * (Ib - 3) + c20 * (Ib - 3) * (Ib - 3);
    out.P = W1 * g;
    if (!tangent) return out;
    for (int i = 0; i < 2; ++i)
        for (int Jc = 0; Jc < 2; ++Jc)
            for (int k = 0; k < 2; ++k)
                for (int L = 0; L < 2; ++L) {
                    // ∂g_iJ/∂F_kL = −⅔ FiT_kL g_iJ + J^{−2/3}[2δ_ik δ_JL − (4/3) F_kL FiT_iJ + (2/3) I₁ FiT_iL FiT_kJ]
                    const double dg = -(2.0 / 3.0) * FiT(k, L) * g(i, Jc) +
                                      Jm23 * (2.0 * (i == k) * (Jc == L) - (4.0 / 3.0) * F(k, L) * FiT(i, Jc) +
                                              (2.0 / 3.0) * I1 * FiT(i, L) * FiT(k, Jc));
                    out.A(ij(i, Jc), ij(k, L)) = W2 * g(i, Jc) * g(k, L) + W1 * dg;
                }
    return out;
}

StressTangent logVolumetric(const Matrix2& F, double bulk, bool tangent) {
    StressTangent out;
    const double J = F.determinant();
    const Matrix2 FiT = F.inverse().transpose();
    const double lnJ = std::log(J);
    const double U1 = bulk * lnJ / J, U2 = bulk * (1 - lnJ) / (J * J);  // U′, U″
    out.energy = 0.5 * bulk * lnJ * lnJ;
    out.P = U1 * J * FiT;
    if (!tangent) return out;
    for (int i = 0; i < 2; ++i)
        for (int Jc = 0; Jc < 2; ++Jc)
            for (int k = 0; k < 2; ++k)
                for (int L = 0; L < 2; ++L)
                    out.A(ij(i, Jc), ij(k, L)) =
                        (U2 * J + U1) * J * FiT(i, Jc) * FiT(k, L) - U1 * J * FiT(i, L) * FiT(k, Jc);
    return out;
}

// With u = F·a₀, w = C·a₀ = Fᵀ·u, I₄ = u·u, I₅ = w·w and r = I₅/I₄:
//   P = 2G/I₄²·Q,  Q = u⊗w + (F·w)⊗a₀ − 2r·u⊗a₀,  ∂r/∂F = 2(Q + r·u⊗a₀)/I₄,
//   A_iJkL = 2G/I₄²·(∂Q_iJ/∂F_kL − 4/I₄·Q_iJ·u_k·a_L).
StressTangent fibreShear(const Matrix2& F, const Eigen::Vector2d& a, double G, bool tangent) {
    StressTangent out;
    const Eigen::Vector2d u = F * a, w = F.transpose() * u, Fw = F * w;
    const double I4 = u.squaredNorm(), I5 = w.squaredNorm(), r = I5 / I4;
    const Matrix2 Q = u * w.transpose() + Fw * a.transpose() - 2 * r * u * a.transpose();
    const double c = 2 * G / (I4 * I4);
    out.energy = G * (r / I4 - 1);
    out.P = c * Q;
    if (!tangent) return out;
    const Matrix2 FFt = F * F.transpose();
    for (int i = 0; i < 2; ++i)
        for (int Jc = 0; Jc < 2; ++Jc)
            for (int k = 0; k < 2; ++k)
                for (int L = 0; L < 2; ++L) {
                    const double dr = 2 * (Q(k, L) + r * u(k) * a(L)) / I4;
                    const double dQ = (i == k) * a(L) * w(Jc) + u(i) * ((Jc == L) * u(k) + F(k, Jc) * a(L)) +
                                      ((i == k) * w(L) + F(i, L) * u(k) + FFt(i, k) * a(L)) * a(Jc) -
                                      2 * dr * u(i) * a(Jc) - 2 * r * (i == k) * a(L) * a(Jc);
                    out.A(ij(i, Jc), ij(k, L)) = c * (dQ - 4 / I4 * Q(i, Jc) * u(k) * a(L));
                }
    return out;
}

StressTangent linearDeviatoric(const Matrix2& F, double mu, bool tangent) {
    StressTangent out;
    const Matrix2 eps = 0.5 * (F + F.transpose()) - Matrix2::Identity();
    const double tr = eps.trace();
    out.P = 2 * mu * (eps - tr / 3.0 * Matrix2::Identity());
    out.energy = mu * ((eps.array() * eps.array()).sum() - tr * tr / 3.0);
    if (!tangent) return out;
    for (int i = 0; i < 2; ++i)
        for (int Jc = 0; Jc < 2; ++Jc)
            for (int k = 0; k < 2; ++k)
                for (int L = 0; L < 2; ++L)
                    out.A(ij(i, Jc), ij(k, L)) =
                        mu * ((i == k) * (Jc == L) + (i == L) * (Jc == k)) - (2.0 / 3.0) * mu * (i == Jc) * (k == L);
    return out;
}

StressTangent linearVolumetric(const Matrix2& F, double bulk, bool tangent) {
    StressTangent out;
    const double tr = F.trace() - 2.0;
    out.P = bulk * tr * Matrix2::Identity();
    out.energy = 0.5 * bulk * tr * tr;
    if (!tangent) return out;
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 2; ++k) out.A(ij(i, i), ij(k, k)) = bulk;
    return out;
}

}  // namespace glossa::biomech
