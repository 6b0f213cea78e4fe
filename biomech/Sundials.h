// Sundials.h (private to biomech/): SUNDIALS (Hindmarsh et al. 2005; Gardner et al. 2022) and
// SuiteSparse's KLU (Davis & Palamadai Natarajan 2010) wrapped once, with RAII: every handle
// owns its C object and frees it however the scope is left.
#pragma once
#include <klu.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "glossa/biomech/FemBody.h"

namespace glossa::biomech::sundials {

class Context {
public:
    Context() {
        if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
    }
    ~Context() { SUNContext_Free(&ctx_); }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    operator SUNContext() const { return ctx_; }

private:
    SUNContext ctx_ = nullptr;
};

struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
using NVector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
inline NVector makeVector(long n, SUNContext ctx) {
    NVector v(N_VNew_Serial(n, ctx));
    if (!v) throw std::runtime_error("N_VNew_Serial failed");
    N_VConst(0.0, v.get());
    return v;
}
inline double* data(const NVector& v) { return N_VGetArrayPointer(v.get()); }

struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
struct SolverDeleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;

// A solver's memory block (IDA's, KINSOL's) with its own free function, which takes void**.
template <void (*Free)(void**)>
class Memory {
public:
    explicit Memory(void* mem) : mem_(mem) {
        if (!mem_) throw std::runtime_error("SUNDIALS: out of memory");
    }
    ~Memory() { Free(&mem_); }
    Memory(const Memory&) = delete;
    Memory& operator=(const Memory&) = delete;
    void* get() const { return mem_; }

private:
    void* mem_;
};

// A flag's name from SUNDIALS' own table (the returned string is malloc'ed there).
template <char* (*Name)(long)>
std::string flagName(long flag) {
    char* s = Name(flag);
    std::string name = s ? s : "unknown flag";
    std::free(s);
    return name;
}

// KLU on a matrix whose pattern is fixed: analysed once, factorised the first time, then
// refactorised with the same pivot order (a new factorisation when the pivots degrade).
class Klu {
public:
    Klu() { klu_defaults(&common_); }
    ~Klu() {
        if (numeric_) klu_free_numeric(&numeric_, &common_);
        if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
    }
    Klu(const Klu&) = delete;
    Klu& operator=(const Klu&) = delete;
    bool factorise(SparseMatrix& a) {
        int* ap = a.outerIndexPtr();
        int* ai = a.innerIndexPtr();
        if (!symbolic_) symbolic_ = klu_analyze(static_cast<int>(a.cols()), ap, ai, &common_);
        if (!symbolic_) return false;
        if (numeric_ && klu_refactor(ap, ai, a.valuePtr(), symbolic_, numeric_, &common_) &&
            klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > 1e-12)
            return true;
        if (numeric_) klu_free_numeric(&numeric_, &common_);
        numeric_ = klu_factor(ap, ai, a.valuePtr(), symbolic_, &common_);
        return numeric_ != nullptr;
    }
    bool solve(double* b, int n) { return klu_solve(symbolic_, numeric_, n, 1, b, &common_) != 0; }

private:
    klu_common common_{};
    klu_symbolic* symbolic_ = nullptr;
    klu_numeric* numeric_ = nullptr;
};

}  // namespace glossa::biomech::sundials
