// The tongue's integrator: SUNDIALS' IDA on TongueDynamics, with a linear solver of its own
// that reduces Newton's system to the positions and factorises it by KLU. The only file that
// steps the tongue in time.
#include "glossa/biomech/TongueSimulation.h"

#include <ida/ida.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "Sundials.h"
#include "glossa/InputError.h"

namespace glossa::biomech {
namespace {

using namespace sundials;
using IdaMemory = Memory<IDAFree>;

// What IDA's callbacks need. A C callback must not throw: an exception is kept and rethrown.
struct Problem {
    TongueDynamics& dynamics;
    const MotorCommands& commands;
    Klu klu;
    int inverted = -1;             // the last inverted element (−1: none)
    std::string message;           // SUNDIALS' last error message
    std::exception_ptr error;      // an exception from a callback
    std::vector<double> b1;        // the linear solver's copy of the right-hand side's first half
    std::vector<double> bordered;  // its right-hand side and solution of the bordered system
    template <class F>
    int guarded(F&& f) {
        try {
            return f();
        } catch (...) {
            error = std::current_exception();
            return -1;
        }
    }
};

int residualFn(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
    auto& p = *static_cast<Problem*>(user);
    return p.guarded([&] {
        int bad = -1;
        const bool ok = p.dynamics.residual(N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                            p.dynamics.lambdaAt(p.commands, t), N_VGetArrayPointer(r), bad);
        if (!ok) p.inverted = bad;
        return ok ? 0 : 1;  // an inverted element: recoverable, IDA retries a smaller step
    });
}

// IDA's "Jacobian" is the operator's reduced matrix N = P + c·Q (TongueDynamics.h): the matrix
// handed to IDA is an empty handle, and the linear solver below reads N from the operator.
int jacobianFn(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix, void* user, N_Vector, N_Vector,
               N_Vector) {
    auto& p = *static_cast<Problem*>(user);
    return p.guarded([&] {
        int bad = -1;
        const bool ok = p.dynamics.jacobian(N_VGetArrayPointer(y), p.dynamics.lambdaAt(p.commands, t), cj, bad);
        if (!ok) p.inverted = bad;
        return ok ? 0 : 1;
    });
}

SUNMatrix_ID matrixId(SUNMatrix) { return SUNMATRIX_CUSTOM; }
int matrixZero(SUNMatrix) { return 0; }  // the operator writes every value
void matrixDestroy(SUNMatrix m) { SUNMatFreeEmpty(m); }
Matrix operatorMatrix(SUNContext ctx) {
    Matrix m(SUNMatNewEmpty(ctx));
    if (!m) throw std::runtime_error("SUNMatNewEmpty failed");
    m->ops->getid = matrixId;
    m->ops->zero = matrixZero;
    m->ops->destroy = matrixDestroy;
    return m;
}

// The linear solver: J·[δx; δv] = [b₁; b₂] with J = [[c·I, −I], [P, Q]] is solved as
// N·δx = b₂ + Q·b₁ (KLU on the bordered form of N, TongueDynamics.h), δv = c·δx − b₁, with the c of the last Jacobian (IDA rescales for
// a changed c itself, as for any direct solver).
SUNLinearSolver_Type solverType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
int solverSetup(SUNLinearSolver s, SUNMatrix) {
    auto& p = *static_cast<Problem*>(s->content);
    return p.guarded([&] {
        return p.klu.factorise(const_cast<SparseMatrix&>(p.dynamics.newtonMatrix())) ? 0 : SUNLS_PACKAGE_FAIL_REC;
    });
}
int solverSolve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, double) {
    auto& p = *static_cast<Problem*>(s->content);
    return p.guarded([&] {
        const int n = p.dynamics.unknowns();
        const double* bb = N_VGetArrayPointer(b);
        p.b1.assign(bb, bb + n);  // b may alias x
        double* xx = N_VGetArrayPointer(x);
        p.bordered.assign(p.dynamics.newtonSize(), 0.0);
        p.dynamics.qTimes(p.b1.data(), p.bordered.data());
        for (int k = 0; k < n; ++k) p.bordered[k] += bb[n + k];
        if (!p.klu.solve(p.bordered.data(), p.dynamics.newtonSize())) return SUNLS_PACKAGE_FAIL_REC;
        std::copy(p.bordered.begin(), p.bordered.begin() + n, xx);
        const double c = p.dynamics.jacobianCoefficient();
        for (int k = 0; k < n; ++k) xx[n + k] = c * xx[k] - p.b1[k];
        return 0;
    });
}
int solverFree(SUNLinearSolver s) {
    s->content = nullptr;
    SUNLinSolFreeEmpty(s);
    return 0;
}
LinearSolver reducedSolver(SUNContext ctx, Problem& p) {
    LinearSolver s(SUNLinSolNewEmpty(ctx));
    if (!s) throw std::runtime_error("SUNLinSolNewEmpty failed");
    s->content = &p;
    s->ops->gettype = solverType;
    s->ops->setup = solverSetup;
    s->ops->solve = solverSolve;
    s->ops->free = solverFree;
    return s;
}

// Where a failed run went wrong: the node whose position or velocity has the largest weighted
// local error estimate.
std::string worstNode(void* mem, const TongueDynamics& dynamics, N_Vector scratch, const Vector& x) {
    const int n = dynamics.unknowns();
    NVector ewt = makeVector(2 * n, scratch->sunctx);
    if (IDAGetErrWeights(mem, ewt.get()) < 0 || IDAGetEstLocalErrors(mem, scratch) < 0) return "no error estimate";
    const double* e = N_VGetArrayPointer(scratch);
    int worst = 0;
    for (int k = 1; k < 2 * n; ++k)
        if (std::abs(data(ewt)[k] * e[k]) > std::abs(data(ewt)[worst] * e[worst])) worst = k;
    return "largest local error at " + dynamics.nodeLocation(worst % n, x);
}

void errorHandler(int, const char*, const char* function, char* msg, void* user) {
    static_cast<Problem*>(user)->message = std::string(function) + ": " + msg;
}

void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed");
}

// IDA's options, callbacks and linear solver (owned by the caller).
void configure(void* mem, const SimulationSettings& s, Problem& p, SUNLinearSolver ls, SUNMatrix a) {
    check(IDASetUserData(mem, &p), "IDASetUserData");
    check(IDASetErrHandlerFn(mem, errorHandler, &p), "IDASetErrHandlerFn");
    check(IDASetMaxStep(mem, s.max_step_s), "IDASetMaxStep");
    check(IDASetMinStep(mem, s.min_step_s), "IDASetMinStep");
    check(IDASetMaxOrd(mem, s.max_order), "IDASetMaxOrd");
    check(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
    check(IDASetLinearSolver(mem, ls, a), "IDASetLinearSolver");
    check(IDASetJacFn(mem, jacobianFn), "IDASetJacFn");
}

}  // namespace

void SimulationSettings::validate() const {
    if (!(frame_s > 0 && frame_s <= 1)) throw std::invalid_argument("frame step must be within 0..1 s");
    if (!(tolerance_m > 0 && tolerance_m <= 1e-3)) throw std::invalid_argument("tolerance must be within 0..1 mm");
    if (!(velocity_time_s > 0 && min_step_s > 0 && max_step_s > min_step_s))
        throw std::invalid_argument("inconsistent step settings");
    if (max_order < 1 || max_order > 5) throw std::invalid_argument("BDF order must be within 1..5");
}

std::string statsLine(const SimulationStats& s) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "%ld steps, %ld residual and %ld Jacobian evaluations, %ld linear setups, %ld nonlinear iterations, "
                  "%ld error-test and %ld convergence failures",
                  s.steps, s.residual_evaluations, s.jacobian_evaluations, s.linear_setups, s.nonlinear_iterations,
                  s.error_test_failures, s.convergence_failures);
    return buf;
}

TongueSimulation::TongueSimulation(const TongueModel& model, const SimulationSettings& settings)
    : s_((settings.validate(), settings)),
      dynamics_(model, settings.forces, settings.tissue_damping, settings.lagged_coefficients) {}

std::vector<TongueFrame> TongueSimulation::run(const MotorCommands& commands, double t0, double t1,
                                               const std::function<void(double)>& progress) {
    const int n = dynamics_.unknowns();
    Context ctx;
    NVector y = makeVector(2 * n, ctx), yp = makeVector(2 * n, ctx), atol = makeVector(2 * n, ctx),
            out = makeVector(2 * n, ctx);
    Problem p{dynamics_, commands, {}, -1, {}, {}, {}, {}};
    // At rest, v = 0; the accelerations balance the forces there (zero for the rest posture).
    const Vector x0 = dynamics_.restPositions();
    dynamics_.gather(x0, data(y));
    dynamics_.refreshDamping(x0, Vector::Zero(x0.size()), dynamics_.lambdaAt(commands, t0));
    if (residualFn(t0, y.get(), yp.get(), out.get(), &p) != 0)
        throw SimulationError("the tongue simulation failed at the start: the rest state is not valid");
    for (int k = 0; k < n; ++k) data(yp)[n + k] = -data(out)[n + k] / dynamics_.freeMass(k);
    for (int k = 0; k < n; ++k) {
        data(atol)[k] = s_.tolerance_m;
        data(atol)[n + k] = s_.tolerance_m / s_.velocity_time_s;
    }
    IdaMemory ida(IDACreate(ctx));
    void* mem = ida.get();
    check(IDAInit(mem, residualFn, t0, y.get(), yp.get()), "IDAInit");
    check(IDASVtolerances(mem, 0.0, atol.get()), "IDASVtolerances");
    Matrix a = operatorMatrix(ctx);
    LinearSolver ls = reducedSolver(ctx, p);
    configure(mem, s_, p, ls.get(), a.get());

    // IDA stops on the commands' breakpoints (the corners of the λ ramps, where a BDF
    // interpolant through the corner would reject steps) and on t1.
    std::vector<double> breaks;
    for (double tc : commands.time_s)
        if (tc > t0 + 1e-9 && tc < t1 - 1e-9) breaks.push_back(tc);
    breaks.push_back(t1);
    std::sort(breaks.begin(), breaks.end());
    const long nframes = std::lround((t1 - t0) / s_.frame_s);
    std::vector<TongueFrame> frames{dynamics_.frame(t0, x0, dynamics_.lambdaAt(commands, t0))};
    long next_frame = 1;
    double t = t0;
    for (double stop : breaks) {
        check(IDASetStopTime(mem, stop), "IDASetStopTime");
        while (t < stop - 1e-12) {
            const int flag = IDASolve(mem, stop, &t, y.get(), yp.get(), IDA_ONE_STEP);
            if (p.error) std::rethrow_exception(p.error);
            if (flag < 0) {
                char buf[120];
                std::snprintf(buf, sizeof buf, "the tongue simulation failed at t = %.6f s: ", t);
                std::string msg = buf + flagName<IDAGetReturnFlagName>(flag) + " (" + p.message + ")";
                const Vector x = dynamics_.positions(data(y));
                msg += "; " + (p.inverted >= 0 ? dynamics_.elementLocation(p.inverted, x)
                                               : worstNode(mem, dynamics_, out.get(), x));
                throw SimulationError(msg);
            }
            if (flag == IDA_TSTOP_RETURN) t = stop;
            // Frames in the step just taken, from IDA's interpolating polynomial.
            for (; next_frame <= nframes && t0 + next_frame * s_.frame_s <= t + 1e-9; ++next_frame) {
                const double tf = std::min(t0 + next_frame * s_.frame_s, t);
                check(IDAGetDky(mem, tf, 0, out.get()), "IDAGetDky");
                frames.push_back(dynamics_.frame(tf, dynamics_.positions(data(out)), dynamics_.lambdaAt(commands, tf)));
                if (progress) progress((tf - t0) / (t1 - t0));
            }
            // The lagged coefficients follow the accepted state.
            dynamics_.stepAccepted(dynamics_.positions(data(y)), dynamics_.velocities(data(y) + n),
                                   dynamics_.lambdaAt(commands, t));
        }
    }
    IDAGetNumSteps(mem, &stats_.steps);
    IDAGetNumResEvals(mem, &stats_.residual_evaluations);
    IDAGetNumJacEvals(mem, &stats_.jacobian_evaluations);
    IDAGetNumLinSolvSetups(mem, &stats_.linear_setups);
    IDAGetNumNonlinSolvIters(mem, &stats_.nonlinear_iterations);
    IDAGetNumErrTestFails(mem, &stats_.error_test_failures);
    IDAGetNumNonlinSolvConvFails(mem, &stats_.convergence_failures);
    return frames;
}

}  // namespace glossa::biomech
