#include "glossa/biomech/StaticSolver.h"

#include <Eigen/SparseLU>
#include <cmath>

namespace glossa::biomech {

void applyDirichlet(SparseMatrix& K, Vector& rhs, const std::vector<bool>& fixed) {
    for (int col = 0; col < K.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(K, col); it; ++it)
            if (fixed[it.row()] || fixed[it.col()]) it.valueRef() = (it.row() == it.col()) ? 1.0 : 0.0;
    for (int d = 0; d < rhs.size(); ++d)
        if (fixed[d]) rhs[d] = 0;
}

NewtonResult solveStatic(const FemBody& body, const std::vector<bool>& fixed, const Vector& f_ext, Vector& x,
                         const NewtonSettings& settings) {
    NewtonResult result;
    SparseMatrix K = body.pattern();
    Eigen::SparseLU<SparseMatrix> lu;
    lu.analyzePattern(K);
    Vector f(body.dofs());
    double size = 0;
    for (const auto& p : body.mesh().nodes_m) size = std::max(size, p.cwiseAbs().maxCoeff());
    for (int step = 1; step <= settings.load_steps; ++step) {
        const Vector load = f_ext * (static_cast<double>(step) / settings.load_steps);
        result.converged = false;
        for (int it = 0; it < settings.max_iterations; ++it) {
            ++result.iterations;
            if (!body.internalForces(x, f, &K, &result.inverted_element)) return result;
            Vector rhs = load - f;
            applyDirichlet(K, rhs, fixed);
            lu.factorize(K);
            if (lu.info() != Eigen::Success) return result;
            Vector dx = lu.solve(rhs);
            // Backtrack while the full correction would invert an element (large steps of a
            // quasi-incompressible body overshoot); the residual is re-evaluated next turn.
            for (int cut = 0; cut < 20; ++cut) {
                if (body.internalForces(x + dx, f, nullptr)) break;
                dx *= 0.5;
            }
            x += dx;
            result.correction = dx.cwiseAbs().maxCoeff();
            if (result.correction < settings.tolerance * size) {
                result.converged = true;
                break;
            }
        }
        if (!result.converged) return result;
    }
    result.inverted_element = -1;
    return result;
}

}  // namespace glossa::biomech
