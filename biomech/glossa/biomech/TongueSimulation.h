// TongueSimulation: the tongue's motion under motor commands,
//   M·a + C·v + f_int(x) = f_muscles(x, v) + f_hyoid(x) + f_contact(x) (+ gravity),
// with Rayleigh damping C = α·M + β·K₀ (K₀: tangent at rest; Buchaillard 2009), integrated by
// the implicit trapezoidal Newmark scheme (β = ¼, γ = ½) with a modified Newton method on the full
// analytic Jacobian — a sparse part (pattern analysed once, sparse LU) plus one rank-one term per
// stiff active muscle fibre, solved by the Woodbury identity; factorised at the step's first iteration
// and every few iterations after — and adaptive steps controlled by the
// Zienkiewicz–Xie (1991) local error estimate e = (β − ⅙)·h²·(a_{n+1} − a_n).
// The stiffening of active muscle regions is set from the muscle forces at the start of each
// step (the only explicit coupling). Steps land on every output frame and command breakpoint. A step whose Newton
// iteration fails or inverts an element is retried at half the step; below the minimum step
// the run stops with a SimulationError naming the time and the element.
#pragma once
#include <Eigen/LU>
#include <Eigen/SparseLU>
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
    double tolerance_m = 1e-5;      // local displacement error per step (positions move < 0.01 mm vs 2 µm)
    double initial_step_s = 5e-4, min_step_s = 1e-5, max_step_s = 0.005;  // s
    int max_newton_iterations = 12;
    double newton_tolerance_m = 1e-7;  // Newton correction, m
    int jacobian_refresh = 6;          // modified Newton: a new factorisation every this many iterations
    double jacobian_reuse_ratio = 2.0; // reuse the matrix for step sizes within this factor of its own
    void validate() const;          // throws std::invalid_argument
};

struct TongueFrame {
    double time_s = 0;
    std::vector<Eigen::Vector2d> x;        // node positions, m
    double penetration_m = 0, contact_force_n = 0;
    std::vector<double> muscle_force_n;
};

struct SimulationStats {
    int steps = 0, rejected = 0, newton_iterations = 0;
};

class TongueSimulation {
public:
    TongueSimulation(const TongueModel& model, const SimulationSettings& settings);

    const TongueForces& forces() const { return forces_; }
    // Frames at t0, t0 + frame, …, t1. `commands` name model muscles (others are at rest).
    std::vector<TongueFrame> run(const MotorCommands& commands, double t0, double t1,
                                 const std::function<void(double)>& progress = {});
    const SimulationStats& stats() const { return stats_; }

private:
    std::vector<double> offsets(const MotorCommands& c, double t) const;
    bool step(double t, double h, const std::vector<double>& lambda, Vector& x, Vector& v, Vector& a, int& bad) ;
    void evaluate(const Vector& x, const Vector& v, const std::vector<double>& lambda, Vector& r, SparseMatrix* Kx,
                  SparseMatrix* Kv, std::vector<TongueForces::RankOne>* low_rank, bool& ok, int& bad);
    // The Newton matrix S + U·Qᵀ: S factorised in lu_, U and Q from the active fibres.
    struct NewtonMatrix {
        Eigen::MatrixXd Z, Q;                     // Z = S⁻¹U
        Eigen::PartialPivLU<Eigen::MatrixXd> small;  // I + QᵀZ
        bool has_low_rank = false;
    };
    void prepareNewton(const std::vector<TongueForces::RankOne>& low_rank, double cv, NewtonMatrix& nm);
    Vector solveNewton(const NewtonMatrix& nm, const Vector& res);
    TongueFrame frame(double t, const Vector& x, const std::vector<double>& lambda);
    std::string failureMessage(double t, int inverted_element, const Vector& x) const;

    const TongueModel& model_;
    SimulationSettings s_;
    FemBody body_;
    TongueForces forces_;
    Vector mass_;
    SparseMatrix pattern_, damping_k_;  // K₀ in the joint pattern
    std::vector<int> fem_slot_;          // FEM tangent value k → joint pattern value index
    std::vector<int> diag_slot_;         // per dof: its diagonal entry
    std::vector<int> dirichlet_off_;     // entries zeroed for fixed dofs (off-diagonal)
    Eigen::SparseLU<SparseMatrix> lu_;   // pattern analysed once
    SparseMatrix kint_, kx_, kv_, jac_;  // work matrices (fixed patterns)
    NewtonMatrix newton_;                // kept across steps of the same size (as IDA does)
    double newton_h_ = -1;               // the step size newton_ was made for; < 0: none
    bool slow_step_ = false;             // the last step needed many iterations: refresh at once
    int stuck_node_ = 0;                 // node of the largest Newton correction (for messages)
    std::vector<bool> fixed_;
    std::vector<double> stiffening_;
    SimulationStats stats_;
};

}  // namespace glossa::biomech
