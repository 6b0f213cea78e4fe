// FemBody: the elastic body's internal forces and tangent stiffness in the total Lagrangian
// formulation (Bathe 1996, ch. 6; Belytschko et al. 2000, ch. 4): bilinear quadrilaterals,
// isochoric stress at 2×2 Gauss points, volumetric stress at the element centre (selective
// reduced integration: no volumetric locking at ν → 0.5), plane strain, slice thickness t.
// The sparse pattern of the tangent is built once; every assembly only writes values.
// Degrees of freedom: x = [x₀, y₀, x₁, y₁, …], current node positions in metres.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "glossa/biomech/Material.h"
#include "glossa/biomech/Mesh.h"

namespace glossa::biomech {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double>;

// Position of entry (row, col) in the value array of a compressed column-major matrix; throws
// std::logic_error when the pattern has no such entry.
int sparseSlot(const SparseMatrix& m, int row, int col);

class FemBody {
public:
    FemBody(Mesh mesh, Material material);

    const Mesh& mesh() const { return mesh_; }
    const Material& material() const { return material_; }
    int dofs() const { return 2 * mesh_.nodeCount(); }
    Vector referencePositions() const;

    // Per-element stiffness factor (≥ 1; muscle activation stiffens tissue). Default 1.
    void setStiffening(const std::vector<double>& factor);
    // Per element, shear stiffness along fibre directions (Hyperelastic.h, fibreShear), integrated
    // with the isochoric part: an active muscle's tissue stiffened across its fibres. Default none.
    struct FibreShear {
        Eigen::Vector2d direction;  // unit, in the rest configuration
        double shear_pa = 0;        // G
    };
    // Takes the lists and hands back the previous ones in per_element (their storage reused: the
    // integrator sets them at every accepted step).
    void swapFibreShear(std::vector<std::vector<FibreShear>>& per_element);
    // Per-element factor of the bulk modulus alone (else the stiffening factor's): with the
    // fibre shear, the bulk modulus must follow the stiffest shear modulus, or a stiffened
    // element would no longer be quasi-incompressible (κ ≈ 50·μ at ν = 0.49).
    void setVolumetricStiffening(const std::vector<double>& factor);

    // What one pass over the elements computes besides the internal forces f(x).
    struct ElementPass {
        // With viscosity_s = β > 0: the Kelvin–Voigt force β·K_mat(x)·v added to f, integrated
        // as a stress β·A_mat:Ḟ at each point (no matrix assembled).
        const Vector* velocity = nullptr;
        double viscosity_s = 0;
        SparseMatrix* tangent = nullptr;           // ∂f/∂x of the elastic forces
        SparseMatrix* material_tangent = nullptr;  // K_mat(x) (see materialTangent)
    };
    // Internal forces f(x) (N) and what the pass asks for; the matrices written into the fixed
    // pattern. Returns false, with the element's index in *inverted, when an element has
    // J ≤ 0 at an integration point (then f and the matrices are not valid).
    bool internalForces(const Vector& x, Vector& f, const ElementPass& pass, int* inverted = nullptr) const;
    bool internalForces(const Vector& x, Vector& f, SparseMatrix* K, int* inverted = nullptr) const {
        ElementPass pass;
        pass.tangent = K;
        return internalForces(x, f, pass, inverted);
    }
    double strainEnergy(const Vector& x) const;  // J
    // The tangent at the rest configuration with the current stiffening, Σ_e s_e·K₀,e, written
    // into the pattern: the stiffness part of the tissue's damping (docs/tongue-model.md).
    void restTangent(SparseMatrix& K) const;
    // The material part of the tangent at x (without the initial-stress part δ_ik·S_JL), with the
    // current stiffening: positive semi-definite for a stable material, where the whole tangent
    // is indefinite under compression. False when an element is inverted.
    bool materialTangent(const Vector& x, SparseMatrix& K) const;

    // A matrix with the tangent's sparsity pattern (zero values), for solvers to analyse once.
    const SparseMatrix& pattern() const { return pattern_; }
    Vector lumpedMass() const;  // per dof, kg (row-sum lumping: ρ·t·∫N_a dA)

private:
    struct Point {                       // one integration point of one element
        Eigen::Matrix<double, 4, 2> dN;  // ∂N_a/∂X
        double weight;                   // Gauss weight · det(∂X/∂ξ) · t
    };
    struct ElementData {
        std::array<Point, 4> gauss;
        Point centre;
        std::array<int, 64> slot;             // position of each 8×8 entry in the sparse values
        std::array<double, 64> rest_tangent;  // the element's tangent at rest, unit stiffening
    };
    template <class Law>
    bool element(int e, const Vector& x, Vector& f, const ElementPass& pass, double* energy) const;
    bool elements(const Vector& x, Vector& f, const ElementPass& pass, double* energy, int* inverted) const;

    Mesh mesh_;
    Material material_;
    std::vector<ElementData> data_;
    std::vector<double> stiffening_;
    std::vector<std::vector<FibreShear>> fibre_shear_;
    std::vector<double> volumetric_stiffening_;  // empty: stiffening_
    SparseMatrix pattern_;
};

}  // namespace glossa::biomech
