// TongueForces: every force on the tongue besides its elasticity, with analytic derivatives —
//  - muscles: Feldman's λ-model along the macrofibres (Payan & Perrier 1997; tongue2d.md):
//      A = l − λ + μ·dl/dt,  F = ρ·(exp(c·A) − 1) for A > 0, else 0 (with a C¹ onset over the
//      first 0.5 mm of A, see MuscleLaw::onset_m),
//    scaled by a Hill-type force–velocity factor while shortening; the tension F acts along
//    every segment of the fibre, i.e. the generalised force is −F·∂l/∂x. Each fibre's λ is the
//    muscle's λ scaled by its rest length over the muscle's longest (tongue2d.md), so the
//    command is one λ per muscle, given as an offset from rest (negative = activation);
//  - hyoid springs pulling the hyoid-attached nodes to their rest positions;
//  - wall contact (WallContact.h): a C¹ penalty force (≈ k·d), with normal damping, along the
//    wall's inner normal, at the surface nodes and the surface curve's points between them;
//  - optional gravity.
// Also the per-element stiffening of active muscle regions (Payan & Perrier 1997: E rises
// linearly with activation from rest to ≈ 16× at maximal contraction).
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/WallContact.h"

namespace glossa::biomech {

struct MuscleLaw {
    double c_per_m = 112;     // 0.112 mm⁻¹ (Payan & Perrier 1997)
    double onset_m = 0.0005;  // C¹ onset of the exponential over the first 0.5 mm of A
    // Each fibre segment's length is √(|s|² + ε²) − ε: a fibre that pulls a node onto its own
    // insertion (HG and SL do in /a/) has no direction at zero length, and its force direction
    // flipped with µm displacements (Newton backtracked for every step of a held /a/). With ε
    // the force fades over the last ≈ ε; a 5-mm segment is ε²/2|s| = 0.025 mm shorter.
    double segment_smoothing_m = 0.0005;
    double mu_s = 0.01;  // damping term of the activation, s
    // ρ per muscle: F reaches the muscle's maximal force at A = saturation (25 mm: a command of
    // −15 mm then gives ≈ 28 % of it at rest length). An assumption, see docs/tongue-model.md.
    double saturation_m = 0.025;
    bool saturate = true;  // F₀ ≤ the fibre's share of F_max, smoothly (tanh)
    // Hill force–velocity while shortening, f_v = (1 − u/v_max)/(1 + u/(k·v_max)), with v_max in
    // rest lengths per second (≈ 10 L₀/s; Zajac 1989) and curvature k = 0.25 (Hill 1938).
    double shortening_speed_max_per_s = 10;
    double hill_k = 0.25;
    double eccentric_enhancement = 0.8;  // lengthening force rises to 1.8× (Katz 1939)
    // Activation stiffening: at maximal activation a muscle's tissue is max_stiffening times as
    // stiff (15 kPa → 250 kPa, Payan & Perrier 1997; tongue2d.md), in proportion to its force.
    //   isotropic: every modulus of its elements (the original 2D model);
    //   fibre_shear: the shear along its fibres only (Hyperelastic.h, fibreShear; the 3D model's
    //     activated muscle "stiffer in the direction orthogonal to its long fibers", Buchaillard
    //     et al. 2009), its stretch along them left to the λ-law's own force–length slope.
    enum class Stiffening { isotropic, fibre_shear };
    Stiffening stiffening = Stiffening::fibre_shear;
    double max_stiffening = 16;
};

struct ForceSettings {
    MuscleLaw muscle;
    ContactLaw contact;  // with the walls (WallContact.h)
    bool gravity = false;
};

class TongueForces {
public:
    TongueForces(const TongueModel& model, const ForceSettings& settings);

    const ForceSettings& settings() const { return s_; }
    const std::vector<std::string>& muscleNames() const { return names_; }
    int muscleIndex(const std::string& name) const;  // -1 if unknown
    double restLength_m(int muscle) const { return longest_[muscle]; }

    // The part of ∂f/∂x, ∂f/∂v that couples a whole fibre: −g·dFdxᵀ and −g·dFdvᵀ with g = ∂l/∂x
    // (rank one per active fibre), kept apart so that the sparse pattern holds only local couplings.
    struct RankOne {
        int fiber = 0;  // its index in fiberDofs()
        std::vector<int> dofs;
        Eigen::VectorXd g, dFdx, dFdv;
    };
    struct Report {
        double penetration_m = 0, contact_force_n = 0;
        std::vector<double> wall_contact_force_n;  // per model wall (the total is contact_force_n)
        std::vector<double> muscle_force_n;        // summed fibre tension per muscle
    };
    // Every (row, column) that add() may write (segment-local fibre terms, node blocks): merge
    // these into the solver's pattern, then bind it (add() writes straight into its values).
    void patternEntries(std::vector<Eigen::Triplet<double>>& entries) const;
    void bindPattern(const SparseMatrix& pattern);

    // ∂f/∂x and ∂f/∂v: the sparse part in matrices with the bound pattern, and the fibres'
    // rank-one parts apart (∂f/∂x ∋ −g·dFdxᵀ, ∂f/∂v ∋ −g·dFdvᵀ).
    struct Derivatives {
        SparseMatrix dfdx, dfdv;
        std::vector<RankOne> low_rank;
    };
    // Add the forces at (x, v) for the muscle λ offsets (m, one per muscle) to f and return each
    // muscle's summed fibre tension (N); the second form also adds their sparse derivatives to
    // d's matrices (which must have the bound pattern) and sets d's rank-one terms.
    std::vector<double> add(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m,
                            Vector& f) const;
    std::vector<double> add(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m, Vector& f,
                            Derivatives& d) const;
    // The per-element stiffening factors of the active muscle regions for the muscle tensions:
    // isotropic, 1 + (max − 1)·a of the most active covering muscle, scaling every modulus; with
    // fibre_shear, 1 + (max − 1)·Σa over the covering muscles, scaling only the bulk modulus
    // (FemBody::setVolumetricStiffening), which must exceed the stiffened shears they add.
    std::vector<double> stiffening(const std::vector<double>& tension_n) const;
    // The fibre-shear stiffening of each element for the muscle tensions: per covering active
    // muscle its fibres' direction and G = (max_stiffening − 1)·a·C10 (with fibre_shear; else none),
    // into `out`, one list per element (refilled in place, so that their storage is reused).
    void fibreShear(const std::vector<double>& tension_n, std::vector<std::vector<FemBody::FibreShear>>& out) const;
    // Per muscle, per element of muscle_elements: its fibres' mean direction there, at rest.
    const std::vector<std::vector<Eigen::Vector2d>>& fibreDirections() const { return fibre_direction_; }
    // Contact and muscle forces at (x, v), for frames and reports.
    Report report(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m) const;
    // The distinct dofs of every fibre: the blocks its rank-one term may fill.
    std::vector<std::vector<int>> fiberDofs() const;

private:
    struct Point {  // p = Σ w_k·x[node_k] + fixed
        std::vector<int> nodes;
        std::vector<double> w;
        Eigen::Vector2d fixed = Eigen::Vector2d::Zero();
    };
    static constexpr int kMaxFiberDofs = 128, kMaxFiberPoints = 32;  // the GIPSA 2D fibres: ≤ 72 dofs, 15 points
    struct FiberData {
        struct Term {
            int local, pos;  // the node's x dof among the fibre's dofs, and among its segment's
            double w;        // signed weight in the segment vector
        };
        int muscle = 0;
        std::vector<Point> points;
        double rest_m = 0;
        std::vector<int> dofs;                         // the fibre's distinct dofs
        std::vector<std::vector<int>> point_local;     // per point: local index of each node's x dof
        std::vector<std::vector<int>> segment_dofs;    // per segment: local dofs of its two points
        std::vector<std::vector<Term>> segment_terms;  // per segment: its nodes' weights
        std::vector<std::vector<int>> segment_slot;    // per segment: their pairs in the bound pattern
    };
    // The one evaluation behind the public calls; d, tension and report may be null.
    void evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda_offset_m, Vector& f,
                  Derivatives* d, std::vector<double>* tension, Report* report) const;
    Eigen::Vector2d position(const Point& p, const Vector& x) const;
    double smoothedLength(const FiberData& fd, const Vector& x) const;
    void addFiber(const FiberData& fd, double lambda_offset, const Vector& x, const Vector& v, Vector& f,
                  SparseMatrix* dfdx, std::vector<RankOne>* low_rank, double& tension) const;

    const TongueModel& model_;
    ForceSettings s_;
    std::vector<std::string> names_;
    std::vector<double> longest_, rho_, fiber_max_n_;    // per muscle
    double onset_shift_m_ = 0, onset_alpha_per_m2_ = 0;  // the force law's C¹ onset, from s_.muscle
    std::vector<FiberData> fibers_;
    std::vector<std::vector<int>> muscle_elements_;
    std::vector<std::vector<Eigen::Vector2d>> fibre_direction_;  // per muscle, per element of it
    void setFibreDirections(const Vector& rest);
    WallContact contact_;
    std::vector<Eigen::Vector2d> hyoid_rest_;
    Eigen::Index bound_nonzeros_ = -1;  // of the bound pattern
    std::vector<int> node_slot_;        // per node: slots of its 2×2 diagonal block (xx, xy, yx, yy)
};

}  // namespace glossa::biomech
