// TongueSimulation: the tongue's motion under motor commands (TongueDynamics, the equations of
// motion) integrated by SUNDIALS' IDA — variable-order, variable-step BDF on the implicit form
// F(t, y, ẏ) = 0 with y = (x, v), error control on the positions (and velocities, scaled by a
// time), dense output for the frames (IDAGetDky), stops at the commands' breakpoints (the
// corners of the λ ramps) — and Newton's linear systems reduced to the positions and
// factorised by SuiteSparse's KLU on a pattern analysed once (biomech/TongueSimulation.cpp).
// The tissue's damping tangent and the activation stiffening are lagged: refreshed from the
// state after every accepted step. A SUNDIALS failure throws SimulationError naming the time,
// SUNDIALS' flag and its message.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "glossa/MotorCommands.h"
#include "glossa/biomech/TongueDynamics.h"
#include "glossa/biomech/TongueForces.h"
#include "glossa/biomech/TongueModel.h"

namespace glossa::biomech {

struct SimulationSettings {
    using TissueDamping = biomech::TissueDamping;
    ForceSettings forces;
    double frame_s = 0.005;
    TissueDamping tissue_damping = TissueDamping::material;
    // The one accuracy setting (`--tolerance MM`): IDA's absolute tolerance on the node
    // positions; the velocities' is tolerance_m / velocity_time_s. The default is chosen by
    // measurement (docs/tongue-model.md: against 1/100 of it, contours within 0.1 mm and exact
    // formants within 1 % on /kak/, /kik/, /kuk/).
    double tolerance_m = 5e-6;
    double velocity_time_s = 0.1;
    // Steps within [min, max]: a tongue that needs steps below 1 µs is being crushed (elements
    // inverting at every longer step), and the run stops there rather than integrate it.
    double min_step_s = 1e-6, max_step_s = 0.005;
    // BDF order ≤ this (1…5). 3, by the same measurement as the tolerance: with order 5 the
    // planned stops' /kik/ moves F1 of its vowel by 1.2 % from the tight run, with order 3 by
    // 0.1 % in every example for ≈ 5 % more steps (tolerance / 3 instead: +35 %; docs/results.md).
    int max_order = 3;
    bool lagged_coefficients = false;
    void validate() const;  // throws std::invalid_argument
};

// SUNDIALS' own counters of one run.
struct SimulationStats {
    long steps = 0, residual_evaluations = 0, jacobian_evaluations = 0, linear_setups = 0, nonlinear_iterations = 0,
         error_test_failures = 0, convergence_failures = 0;
};
std::string statsLine(const SimulationStats& s);  // "steps N, residuals N, …"

class TongueSimulation {
public:
    using Linearisation = biomech::Linearisation;
    TongueSimulation(const TongueModel& model, const SimulationSettings& settings);

    const TongueForces& forces() const { return dynamics_.forces(); }
    // Frames at t0, t0 + frame, …, t1. `commands` name model muscles (others are at rest).
    std::vector<TongueFrame> run(const MotorCommands& commands, double t0, double t1,
                                 const std::function<void(double)>& progress = {});
    const SimulationStats& stats() const { return stats_; }

    // The tongue linearised about the state (x, v = 0) under the λ offsets (TongueDynamics).
    Linearisation linearise(const Vector& x, const std::vector<double>& lambda_offset_m) {
        return dynamics_.linearise(x, lambda_offset_m);
    }

private:
    SimulationSettings s_;
    TongueDynamics dynamics_;
    SimulationStats stats_;
};

}  // namespace glossa::biomech
