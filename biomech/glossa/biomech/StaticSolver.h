// Static equilibrium f_int(x) = f_ext of the elastic body by SUNDIALS' KINSOL (Newton with a
// line search) with load stepping, its linear systems factorised by SuiteSparse's KLU
// (sunlinsol_klu) on the tangent's pattern. Fixed degrees of freedom keep the positions they
// have in x.
#pragma once
#include <vector>

#include "glossa/biomech/FemBody.h"

namespace glossa::biomech {

struct StaticSettings {
    int load_steps = 1;
    int max_iterations = 30;
    double tolerance = 1e-10;  // Newton's last correction |Δx|∞, relative to the body's size
};

struct StaticResult {
    bool converged = false;
    long iterations = 0;
    int inverted_element = -1;
};

// `fixed[d]` true: dof d is prescribed (its value in x). On return x holds the equilibrium.
StaticResult solveStatic(const FemBody& body, const std::vector<bool>& fixed, const Vector& f_ext, Vector& x,
                         const StaticSettings& settings = {});

}  // namespace glossa::biomech
