// Linear prediction: Burg's method and polynomial roots (pure math, no state).
#pragma once
#include <complex>
#include <vector>

namespace glossa::acoustics {

// Scratch memory for burg(), owned by the caller so that a track of thousands of frames
// allocates once.
struct BurgWorkspace {
    std::vector<double> forward, backward, coefficients;
};

// Burg's maximum-entropy method (Burg 1967; the recursion of Press et al., "memcof"): predictor
// coefficients a[1..m] (returned as a[0..m-1]) with x[n] ≈ Σ a[k]·x[n−k]. Returns false when the
// frame has no energy or is too short (n ≤ m).
bool burg(const double* x, int n, int order, std::vector<double>& a, BurgWorkspace& work);
bool burg(const double* x, int n, int order, std::vector<double>& a);

// All roots of z^m − a1·z^{m−1} − … − am (the LPC polynomial) by the Aberth–Ehrlich iteration,
// polished by Newton's method; roots outside the unit circle are reflected inside (z → 1/z̄),
// as Praat's Roots_fixIntoUnitCircle does.
// `roots` may hold a starting guess (e.g. the previous frame's roots, which makes consecutive
// frames converge in a few iterations); it is replaced by the roots.
void lpcRoots(const std::vector<double>& a, std::vector<std::complex<double>>& roots);
std::vector<std::complex<double>> lpcRoots(const std::vector<double>& a);

}  // namespace glossa::acoustics
