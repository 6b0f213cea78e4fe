// Static equilibrium f_int(x) = f_ext by Newton's method with load stepping and a sparse LU
// whose pattern is analysed once. Fixed degrees of freedom keep the positions they have in x.
#pragma once
#include <vector>

#include "glossa/biomech/FemBody.h"

namespace glossa::biomech {

struct NewtonSettings {
    int load_steps = 1;
    int max_iterations = 30;
    double tolerance = 1e-10;  // on |Δx|∞ relative to the body's size
};

struct NewtonResult {
    bool converged = false;
    int iterations = 0;
    double correction = 0;  // last |Δx|∞, m
    int inverted_element = -1;
};

// `fixed[d]` true: dof d is prescribed (its value in x). On return x holds the equilibrium.
NewtonResult solveStatic(const FemBody& body, const std::vector<bool>& fixed, const Vector& f_ext, Vector& x,
                         const NewtonSettings& settings = {});

// Imposes fixed dofs on a linear system in place: row and column set to the identity.
void applyDirichlet(SparseMatrix& K, Vector& rhs, const std::vector<bool>& fixed);

}  // namespace glossa::biomech
