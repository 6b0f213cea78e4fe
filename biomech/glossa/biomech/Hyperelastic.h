// Constitutive laws of soft tissue in plane strain (F₃₃ = 1), written for the total Lagrangian
// formulation: first Piola–Kirchhoff stress P = ∂W/∂F and its tangent A = ∂P/∂F (4×4, index
// (i,J) → 2i+J), split into an isochoric part (integrated at 2×2 Gauss points) and a volumetric
// part (integrated at the element centre: selective reduced integration, against locking).
//
// Isochoric, Yeoh form of the Mooney–Rivlin law used by Buchaillard et al. (2009):
//   W_iso = C10(Ī₁ − 3) + C20(Ī₁ − 3)²,  Ī₁ = J^{−2/3}·(F:F + 1)   (the +1 is λ₃² = 1)
// Volumetric:  U = κ/2·(ln J)².
// Linear option (small strain, geometrically linear): σ = 2μ(ε − tr ε/3·I) + κ·tr ε·I.
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>  // determinant(), inverse()

namespace glossa::biomech {

using Matrix2 = Eigen::Matrix2d;
using Tangent = Eigen::Matrix4d;

struct StressTangent {
    Matrix2 P = Matrix2::Zero();
    Tangent A = Tangent::Zero();
    double energy = 0;  // per unit reference volume
};

// With tangent = false, A is left zero: a residual needs P only, and the 16 entries of A are
// most of the arithmetic (Newton evaluates ≈ 6 residuals per tangent).
// Yeoh isochoric part. c10, c20 in Pa.
StressTangent yeohIsochoric(const Matrix2& F, double c10, double c20, bool tangent = true);
// U = κ/2 (ln J)²; throws nothing: J ≤ 0 gives a non-finite result the caller must reject.
StressTangent logVolumetric(const Matrix2& F, double bulk_pa, bool tangent = true);
// Shear along a fibre direction (Blemker, Pinsky & Delp 2005, their along-fibre shear invariant
// B₁² = I₅/I₄² − 1, I₄ = a₀·C·a₀, I₅ = a₀·C²·a₀, a₀ the unit fibre direction at rest):
//   W = G·(I₅/I₄² − 1),
// zero under any stretch along or across a₀, G·γ² for a small shear γ of the planes containing
// the fibre (so it adds 2G to the tissue's shear modulus for those shears, nothing for the
// others). An active muscle's tissue stiffening: see TongueForces (MuscleLaw::stiffening).
StressTangent fibreShear(const Matrix2& F, const Eigen::Vector2d& a0, double shear_pa, bool tangent = true);
// Small-strain linear elasticity split the same way (F is I + ∇u).
StressTangent linearDeviatoric(const Matrix2& F, double shear_pa, bool tangent = true);
StressTangent linearVolumetric(const Matrix2& F, double bulk_pa, bool tangent = true);

}  // namespace glossa::biomech
