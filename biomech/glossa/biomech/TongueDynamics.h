// TongueDynamics: the tongue's equations of motion as an operator that knows nothing about time
// stepping (in the manner of MFEM's TimeDependentOperator). On the free degrees of freedom,
// with y = (x, v) and the implicit form F(y, ẏ) = 0,
//   F₁ = ẋ − v,
//   F₂ = M·v̇ + C·v + f_int(x) − f_muscles(x, v) − f_hyoid(x) − f_contact(x, v) (+ gravity),
// M lumped, C = α·M + β·K_mat(x, s) the tissue's damping (Buchaillard et al. 2009) with the
// activation stiffening s of the same state (or, lagged, at the last accepted state: refreshDamping).
// Its Jacobian ∂F/∂y + c·∂F/∂ẏ = [[c·I, −I], [P, Q]], P = −∂r/∂x, Q = c·M − ∂r/∂v (r = −F₂
// without the inertia), is given in the reduced form an implicit integrator needs: eliminating
// δv = c·δx − b₁ leaves the n×n matrix N = P + c·Q = c²·M − ∂r/∂x − c·∂r/∂v, and the product
// Q·b. N is the sparse part N₀ (the tissue, the fibres' segment-local terms, the node blocks) plus
// one rank-one term g_f·q_fᵀ per active fibre f (g = ∂l/∂x, q = ∂F/∂x + c·∂F/∂v), which couples
// every dof a fibre crosses: the 108 fibres of the GIPSA slice fill half of N (26 k of 51 k
// entries). So N is never formed: with one more unknown per fibre, μ_f = q_fᵀ·δx, the bordered
// matrix
//   [[N₀, G], [Qᵀ, −I]]·[δx; μ] = [b; 0]      (its Schur complement on δx is N)
// has 16 k entries and its sparse LU half the fill and flops of N's (KLU: 2.1 Mflop, a /kak/
// render's refactorisations take half the time); the pattern is built once. All tangents are analytic (tests/biomech check them by finite differences).
#pragma once
#include <string>
#include <vector>

#include "glossa/MotorCommands.h"
#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/TongueForces.h"
#include "glossa/biomech/TongueModel.h"

namespace glossa::biomech {

struct TongueFrame {
    double time_s = 0;
    std::vector<Eigen::Vector2d> x;  // node positions, m
    double penetration_m = 0, contact_force_n = 0;
    std::vector<double> wall_contact_force_n;  // per model wall, N
    std::vector<double> muscle_force_n;        // per muscle (summed fibre tension), N
};

// The tongue linearised about (x, v = 0): M ü + C u̇ + K u = 0 on the free dofs, K = −∂r/∂x and
// C = −∂r/∂v of every force, dense.
struct Linearisation {
    Eigen::VectorXd mass;                // lumped, kg
    Eigen::MatrixXd damping, stiffness;  // N·s/m, N/m
};

// The stiffness part of the tissue's damping, β·K: the material tangent at the lagged state (a
// Kelvin–Voigt tissue, the default) or the rest tangent K₀ (classical Rayleigh damping; it makes
// the loaded tongue creep, see docs/tongue-model.md); both with the activation stiffening.
enum class TissueDamping { material, rest };

class TongueDynamics {
public:
    // lagged: the stiffening and the damping tangent are set by refreshDamping (stepAccepted)
    // only; otherwise from the state of every evaluation.
    TongueDynamics(const TongueModel& model, const ForceSettings& forces, TissueDamping damping, bool lagged);

    const TongueForces& forces() const { return forces_; }
    int unknowns() const { return static_cast<int>(free_dofs_.size()); }  // n: free dofs
    // Full-dof vectors from free-dof values (fixed dofs at rest, zero velocity), and back.
    Vector positions(const double* x_free) const;
    Vector velocities(const double* v_free) const;
    void gather(const Vector& full, double* free) const;
    Vector restPositions() const { return body_.referencePositions(); }
    double freeMass(int k) const { return mass_[free_dofs_[k]]; }  // kg
    // λ offset per model muscle at t from commands naming model muscles (others at rest).
    std::vector<double> lambdaAt(const MotorCommands& c, double t) const;

    // The coefficients: activation stiffening and the damping tangent at (x, v); stepAccepted
    // refreshes them if they are lagged.
    void refreshDamping(const Vector& x, const Vector& v, const std::vector<double>& lambda);
    void stepAccepted(const Vector& x, const Vector& v, const std::vector<double>& lambda);
    // F (2n values) at y = (x, v), ẏ = (xdot, a) on the free dofs. False when an element is
    // inverted (its index in `inverted`).
    bool residual(const double* y, const double* ydot, const std::vector<double>& lambda, double* F, int& inverted);
    // The bordered Newton matrix at y for the coefficient c (values in newtonMatrix(), size
    // newtonSize() ≥ n: solve it with the right-hand side [b; 0] and keep the first n values),
    // and the velocity block Q of the same Jacobian for qTimes(). False when an element is inverted.
    bool jacobian(const double* y, const std::vector<double>& lambda, double c, int& inverted);
    const SparseMatrix& newtonMatrix() const { return newton_; }
    int newtonSize() const { return static_cast<int>(newton_.rows()); }
    void qTimes(const double* b, double* out) const;  // out = Q·b (n values)
    double jacobianCoefficient() const { return c_; }

    Linearisation linearise(const Vector& x, const std::vector<double>& lambda);
    TongueFrame frame(double t, const Vector& x, const std::vector<double>& lambda) const;
    std::string elementLocation(int element, const Vector& x) const;  // "element E inverted (at x = …)"
    std::string nodeLocation(int free_dof, const Vector& x) const;    // "node N (x = … mm, y = … mm)"

private:
    // r = f_ext(x, v) − f_int(x) − C·v on all dofs; with d, its sparse derivatives and the fibres'
    // rank-one terms (d's matrices then hold ∂r/∂x and ∂r/∂v).
    bool evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda, Vector& r,
                  TongueForces::Derivatives* d, int& inverted);
    void buildNewtonPattern();
    void setStiffening(const std::vector<double>& tension);
    bool setDampingTangent(const Vector& x);  // kdamp_ and damping_k_ at x; false: inverted
    void copyDampingTangent();                // kdamp_ (the FEM's pattern) into damping_k_

    const TongueModel& model_;
    TissueDamping damping_kind_;
    bool lagged_;
    FemBody body_;
    TongueForces forces_;
    Vector mass_;                       // lumped, per dof
    SparseMatrix pattern_, damping_k_;  // joint pattern of all dofs; K_mat(x̄, s̄) in it
    SparseMatrix kint_, kdamp_;         // the FEM tangent and the damping tangent (the FEM's pattern)
    std::vector<int> fem_slot_;         // FEM tangent value k → joint pattern value index
    std::vector<int> diag_slot_;        // per dof: its diagonal entry in the joint pattern
    std::vector<bool> fixed_;
    std::vector<int> free_dofs_, free_index_;  // free k ↔ dof; dof → free index or −1
    std::vector<double> stiffening_;
    std::vector<std::vector<FemBody::FibreShear>> fibre_shear_;  // the lists the body held before (storage reused)
    // The bordered Newton matrix and where each joint-pattern entry (−1: a fixed dof), each free
    // dof's mass and each fibre's border (per fibre dof, −1 if fixed) land in its values.
    struct FiberSlots {
        std::vector<int> column, row;
        int diagonal = 0;
    };
    SparseMatrix newton_;
    std::vector<int> joint_to_newton_, mass_slot_;
    std::vector<FiberSlots> fiber_slots_;
    TongueForces::Derivatives d_;  // the last jacobian()'s derivatives, for qTimes()
    double c_ = 0;
};

}  // namespace glossa::biomech
