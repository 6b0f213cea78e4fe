// TongueSimulation: the tongue's motion under motor commands,
//   M·a + C·v + f_int(x) = f_muscles(x, v) + f_hyoid(x) + f_contact(x) (+ gravity),
// with Rayleigh damping C = α·M + β·K₀(s) (K₀(s): the tangent at rest with the current
// activation stiffening s; Buchaillard 2009), integrated by
// the variable-step BDF2 (L-stable: the muscles' force–velocity and λ-damping terms make the
// system stiff, and the trapezoidal rule let those modes ring) with a damped modified Newton method on the
// full analytic Jacobian (tissue, damping, springs, contact, and every active fibre's rank-one
// term; one dense Cholesky or LU factorisation, kept across steps of similar size and refreshed
// when convergence slows; corrections halved until the residual decreases) and adaptive steps
// controlled by the local error estimate ½·|x_{n+1} − x_pred| (Milne's device with a Taylor
// predictor). The stiffening of active muscle regions is set from the muscle forces at the
// start of each step (the only explicit coupling). Steps land on the command breakpoints;
// frames between come from the steps' dense output (cubic Hermite). A step whose Newton
// iteration fails or inverts an element is retried at half the step; below the minimum step
// the run stops with a SimulationError naming the time and the element.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <functional>
#include <string>
#include <vector>

#include "glossa/MotorCommands.h"
#include "glossa/biomech/FemBody.h"
#include "glossa/biomech/TongueForces.h"
#include "glossa/biomech/TongueModel.h"

namespace glossa::biomech {

struct SimulationSettings {
    ForceSettings forces;
    double frame_s = 0.005;
    // The stiffness part of the tissue's damping, β·K (Material::rayleigh_stiffness_s): K is the
    // material tangent of the current configuration (a Kelvin–Voigt tissue, the default) or the
    // rest tangent K₀ (classical Rayleigh damping; it makes the loaded tongue creep, see
    // docs/tongue-model.md); both with the activation stiffening.
    enum class TissueDamping { material, rest };
    TissueDamping tissue_damping = TissueDamping::material;
    // Local displacement error per step, and Newton's correction. Against 2 µm / 10 nm the /kVk/
    // examples move the dorsum by < 0.02 mm and the vowels' exact formants by < 0.2 %
    // (docs/tongue-model.md), at a third of the cost of 10 µm / 0.1 µm.
    double tolerance_m = 1e-4;
    double initial_step_s = 5e-4, min_step_s = 1e-5, max_step_s = 0.005;  // s
    int max_newton_iterations = 12;
    double newton_tolerance_m = 3e-6;  // Newton correction, m
    // Modified Newton: a new factorisation every this many iterations at most, and the matrix
    // reused for steps whose α₀ (≈ 1.5/h) is within this factor of its own. Tuned on the
    // shipped scores by the factorisation and iteration counts (docs/tongue-model.md).
    int jacobian_refresh = 10;
    double jacobian_reuse_ratio = 3.0;
    // Factorise the Newton matrix's symmetric part by Cholesky (LU where it is not positive
    // definite); false: always J's own LU. The same motion within the tolerances, ≈ 10 % faster.
    bool symmetric_factorisation = true;
    void validate() const;  // throws std::invalid_argument
};

struct TongueFrame {
    double time_s = 0;
    std::vector<Eigen::Vector2d> x;  // node positions, m
    double penetration_m = 0, contact_force_n = 0;
    std::vector<double> wall_contact_force_n;  // per model wall, N
    std::vector<double> muscle_force_n;        // per muscle (summed fibre tension), N
};

struct SimulationStats {
    int steps = 0, rejected = 0, newton_iterations = 0, factorizations = 0;
};

class TongueSimulation {
public:
    TongueSimulation(const TongueModel& model, const SimulationSettings& settings);

    const TongueForces& forces() const { return forces_; }
    // Frames at t0, t0 + frame, …, t1. `commands` name model muscles (others are at rest).
    std::vector<TongueFrame> run(const MotorCommands& commands, double t0, double t1,
                                 const std::function<void(double)>& progress = {});
    const SimulationStats& stats() const { return stats_; }

    // The tongue linearised about the state (x, v = 0) under the λ offsets: M ü + C u̇ + K u = 0
    // on the free dofs, K = −∂r/∂x and C = −∂r/∂v of every force (tissue with its activation
    // stiffening, damping, muscles with their rank-one terms, hyoid springs, contact), dense.
    struct Linearisation {
        Eigen::VectorXd mass;                // lumped, kg
        Eigen::MatrixXd damping, stiffness;  // N·s/m, N/m
    };
    Linearisation linearise(const Vector& x, const std::vector<double>& lambda_offset_m);

private:
    std::vector<double> offsets(const MotorCommands& c, double t) const;
    void updateDamping(const Vector& x);
    void evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda, Vector& r, SparseMatrix* Kx,
                  SparseMatrix* Kv, std::vector<TongueForces::RankOne>* low_rank, bool& ok, int& bad);
    struct State {
        Vector x, v, a, x_prev, v_prev;  // now and one step back
        double h_prev = 0;               // 0: no history yet
        double error_m = 0;              // the last step's local error estimate
    };
    struct Bdf {
        double a0, a1, a2;
    };
    static Bdf bdfCoefficients(const State& s, double h);
    bool bdfResidual(const State& s0, const Bdf& c, const std::vector<double>& lambda, const Vector& xn, bool jacobian,
                     Vector& res, Vector& vn, Vector& an, int& bad);
    bool step(double h, const std::vector<double>& lambda, State& s, int& bad);
    void factorise(const std::vector<TongueForces::RankOne>& terms, double cv);
    Vector solveNewton(const Vector& res) const;
    static Vector hermite(const State& a, const State& b, double t, double h, double tf);
    TongueFrame frame(double t, const Vector& x, const std::vector<double>& lambda);
    std::string failureMessage(double t, int inverted_element, const Vector& x) const;

    const TongueModel& model_;
    SimulationSettings s_;
    FemBody body_;
    TongueForces forces_;
    Vector mass_;
    SparseMatrix pattern_, damping_k_;   // K₀(s), the stiffened rest tangent, in the joint pattern
    std::vector<int> fem_slot_;          // FEM tangent value k → joint pattern value index
    std::vector<int> diag_slot_;         // per dof: its diagonal entry
    SparseMatrix kint_, kx_, kv_, jac_;  // work matrices (fixed patterns)
    // Newton's matrix on the free dofs, in single precision: the corrections only need to point
    // the right way (the residual is double; Newton refines), and its LU is twice as fast.
    using NewtonScalar = float;
    using NewtonMatrix = Eigen::Matrix<NewtonScalar, Eigen::Dynamic, Eigen::Dynamic>;
    NewtonMatrix dense_, symmetric_;
    // Kept across steps of similar size (as IDA does): the Cholesky factor of J's symmetric
    // part, or when that is not positive definite, the LU factors of J.
    Eigen::LLT<NewtonMatrix> llt_;
    Eigen::PartialPivLU<NewtonMatrix> lu_;
    bool use_llt_ = false;
    std::vector<int> free_dofs_, free_index_;  // free dof k ↔ dof; dof → free index or −1
    double newton_a0_ = -1;                    // the α₀ lu_ was made for; < 0: none
    bool slow_step_ = false;                   // the last step needed many iterations: refresh at once
    int stuck_node_ = 0;                       // node of the largest Newton correction (for messages)
    std::vector<bool> fixed_;
    std::vector<double> stiffening_;
    SimulationStats stats_;
};

}  // namespace glossa::biomech
