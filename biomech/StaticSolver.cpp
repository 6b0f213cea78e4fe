#include "glossa/biomech/StaticSolver.h"

#include <kinsol/kinsol.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "Sundials.h"

namespace glossa::biomech {
namespace {

using namespace sundials;

struct Problem {
    const FemBody& body;
    const std::vector<int>& free_dofs;
    const std::vector<int>& free_index;
    Vector x, load;  // all dofs: the current positions (fixed ones prescribed), the load
    SparseMatrix k;  // the tangent
    int inverted = -1;
    std::exception_ptr error;
    void scatter(const double* u) {
        for (size_t j = 0; j < free_dofs.size(); ++j) x[free_dofs[j]] = u[j];
    }
};

int systemFn(N_Vector u, N_Vector f, void* user) {
    auto& p = *static_cast<Problem*>(user);
    try {
        p.scatter(N_VGetArrayPointer(u));
        Vector fint;
        if (!p.body.internalForces(p.x, fint, nullptr, &p.inverted)) return 1;  // recoverable: a shorter step
        double* fv = N_VGetArrayPointer(f);
        for (size_t j = 0; j < p.free_dofs.size(); ++j) fv[j] = fint[p.free_dofs[j]] - p.load[p.free_dofs[j]];
        return 0;
    } catch (...) {
        p.error = std::current_exception();
        return -1;
    }
}

// The tangent on the free dofs, copied into KINSOL's compressed-column matrix.
int jacobianFn(N_Vector u, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector) {
    auto& p = *static_cast<Problem*>(user);
    try {
        p.scatter(N_VGetArrayPointer(u));
        Vector fint;
        if (!p.body.internalForces(p.x, fint, &p.k, &p.inverted)) return 1;
        sunindextype* colptr = SUNSparseMatrix_IndexPointers(J);
        sunindextype* rows = SUNSparseMatrix_IndexValues(J);
        double* val = SUNSparseMatrix_Data(J);
        sunindextype nz = 0;
        for (size_t j = 0; j < p.free_dofs.size(); ++j) {
            colptr[j] = nz;
            for (SparseMatrix::InnerIterator it(p.k, p.free_dofs[j]); it; ++it)
                if (p.free_index[it.row()] >= 0) {
                    rows[nz] = p.free_index[it.row()];
                    val[nz++] = it.value();
                }
        }
        colptr[p.free_dofs.size()] = nz;
        return 0;
    } catch (...) {
        p.error = std::current_exception();
        return -1;
    }
}

void quiet(int, const char*, const char*, char*, void*) {
}  // failures are reported by the result  // failures are reported by the result

}  // namespace

StaticResult solveStatic(const FemBody& body, const std::vector<bool>& fixed, const Vector& f_ext, Vector& x,
                         const StaticSettings& settings) {
    std::vector<int> free_dofs, free_index(body.dofs(), -1);
    for (int d = 0; d < body.dofs(); ++d)
        if (!fixed[d]) {
            free_index[d] = static_cast<int>(free_dofs.size());
            free_dofs.push_back(d);
        }
    const long n = static_cast<long>(free_dofs.size());
    Problem p{body, free_dofs, free_index, x, Vector::Zero(body.dofs()), body.pattern(), -1, {}};
    long nonzeros = 0;
    for (int d : free_dofs)
        for (SparseMatrix::InnerIterator it(body.pattern(), d); it; ++it) nonzeros += free_index[it.row()] >= 0;
    double size = 0;
    for (const auto& q : body.mesh().nodes_m) size = std::max(size, q.cwiseAbs().maxCoeff());

    Context ctx;
    NVector u = makeVector(n, ctx), scale = makeVector(n, ctx);
    for (long j = 0; j < n; ++j) data(u)[j] = x[free_dofs[j]];
    N_VConst(1.0, scale.get());
    Memory<KINFree> kin(KINCreate(ctx));
    Matrix J(SUNSparseMatrix(n, n, nonzeros, CSC_MAT, ctx));
    LinearSolver ls(SUNLinSol_KLU(u.get(), J.get(), ctx));
    if (!J || !ls || KINInit(kin.get(), systemFn, u.get()) < 0 || KINSetUserData(kin.get(), &p) < 0 ||
        KINSetLinearSolver(kin.get(), ls.get(), J.get()) < 0 || KINSetJacFn(kin.get(), jacobianFn) < 0)
        throw std::runtime_error("solveStatic: setting up KINSOL failed");
    KINSetErrHandlerFn(kin.get(), quiet, nullptr);
    KINSetNumMaxIters(kin.get(), settings.max_iterations);
    KINSetMaxSetupCalls(kin.get(), 1);  // a fresh tangent every iteration: Newton's quadratic convergence
    KINSetScaledStepTol(kin.get(), settings.tolerance * size);
    KINSetFuncNormTol(kin.get(), 1e-12);
    StaticResult result;
    for (int step = 1; step <= settings.load_steps; ++step) {
        p.load = f_ext * (static_cast<double>(step) / settings.load_steps);
        // Full Newton steps (KINSOL halves a step whose trial state inverts an element): a line
        // search on ‖F‖ stalls on a nearly incompressible body, whose residual is dominated by
        // the stiff volumetric part.
        const int flag = KINSol(kin.get(), u.get(), KIN_NONE, scale.get(), scale.get());
        if (p.error) std::rethrow_exception(p.error);
        long iterations = 0;
        KINGetNumNonlinSolvIters(kin.get(), &iterations);
        result.iterations += iterations;
        if (flag < 0) {
            result.converged = false;
            return result;
        }
        result.converged = true;
    }
    p.scatter(data(u));
    x = p.x;
    result.inverted_element = -1;
    return result;
}

}  // namespace glossa::biomech
