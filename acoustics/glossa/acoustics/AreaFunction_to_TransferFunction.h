// The vocal tract's volume-velocity transfer function H = U_lips / U_glottis by chain
// (transmission) matrices, glottis → lips (Fant 1960; Badin & Fant 1984; Sondhi & Schroeter 1987).
// Each section is a uniform lossy transmission line with, per unit length,
//   series impedance   z = R' + sL',        L' = ρ/A,  R' = (S/A²)·√(ρμω/2)
//   shunt admittance   y = G' + sC' + Y_w', C' = A/(ρc²),
//                      G' = S(η−1)/(ρc²)·√(λω/(2 c_p ρ)),  Y_w' = S/(R_w + s·m_w)
// with perimeter S = 2√(πA) (circular section), and chain matrix
//   [cosh γl, Z₀ sinh γl; sinh γl / Z₀, cosh γl],  γ = √(zy), Z₀ = z/γ.
// The lips are loaded by Flanagan's radiation impedance, R‖L of a piston in a baffle:
//   L_r = 8ρ/(3π√(πA)),  R_r = 128ρc/(9π²A)  (the waveguide uses the same load).
// The glottis is an ideal volume-velocity source. Everything is written for complex frequency s
// (rad/s) so the formants can be found as the complex poles of H; the √ω of the boundary-layer
// losses is continued analytically as √(−js).
#pragma once
#include <complex>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/TractAcoustics.h"

namespace glossa::acoustics {

using cplx = std::complex<double>;

struct ChainMatrix {
    cplx a{1}, b{0}, c{0}, d{1};  // [P_in; U_in] = [a b; c d]·[P_out; U_out]
};

ChainMatrix sectionChainMatrix(double length_m, double area_m2, const TractAcoustics& ac, cplx s);
ChainMatrix tractChainMatrix(const AreaFunction& af, const TractAcoustics& ac, cplx s);
cplx radiationImpedance(double lip_area_m2, const TractAcoustics& ac, cplx s);

// The denominator of H: U_glottis/U_lips = c·Z_r + d. Its zeros are the formants.
cplx transferDenominator(const AreaFunction& af, const TractAcoustics& ac, cplx s);
cplx transferFunction(const AreaFunction& af, const TractAcoustics& ac, cplx s);

// |H(j2πf)| in dB at the given frequencies (section-major loop, for speed).
std::vector<double> transferMagnitude_db(const AreaFunction& af, const TractAcoustics& ac,
                                         const std::vector<double>& frequency_hz);

}  // namespace glossa::acoustics
