// The vocal tract's volume-velocity transfer function H = U_out / U_glottis by chain
// (transmission) matrices, glottis → lips (Fant 1960; Badin & Fant 1984; Sondhi & Schroeter 1987).
// Each section of area A, length l, perimeter S = 2√(πA) is a lossy T-section (Fant 1960;
// Badin & Fant 1984) whose lossless part is exact: the lossless line of delay τ = l/c is exactly
// the T-section with series arms Z/2 each and shunt Y,
//   Z = 2·Z₀·tanh(sτ/2),  Y = sinh(sτ)/Z₀,  Z₀ = ρc/A,
// and the losses are lumped onto it as in Badin & Fant:
//   series   R = (S·l/A²)·√(ρμω/2)                                  (viscous boundary layer)
//   shunt    G = S·l·(η−1)/(ρc²)·√(λω/(2·c_p·ρ))                     (heat conduction)
//            Y_w = S·l/(R_w + s·m_w)                                 (yielding walls)
// so with no losses the model is the exact closed–open tube, and with losses it is the
// standard lossy T-section model of the reference (acoustics.md). Chain matrix of a T-section:
//   [1 + ZY/2, Z(1 + ZY/4); Y, 1 + ZY/2].
// The lips are loaded by Flanagan's radiation impedance, R‖L of a piston in a baffle:
//   L_r = 8ρ/(3π√(πA)),  R_r = 128ρc/(9π²A)  (the waveguide uses the same load).
// The glottis is a volume-velocity source U_s behind the glottal resistance that the waveguide's
// glottal reflection r_g stands for, Z_g = Z₀(1+r_g)/(1−r_g) with Z₀ of the first section; so
// H = U_lips/U_s = 1/(c·Z_r + d + (a·Z_r + b)/Z_g), and r_g = 1 (lossless) is the ideal source.
//
// The nasal branch. With the velopharyngeal port open (AreaFunction::nasal_port_*), three chains
// meet at the port: K_b glottis → port, K_f port → lips, K_n port → nostrils (TractAcoustics::
// nasal: its sections, the first at the port's area, perimeters × its perimeter factor; the
// nostrils loaded by the same piston radiation as the lips). At the port the pressure P is common
// and the flows add, U_b = U_f + U_n. Loading each outer chain by its radiation, P = α·U_end and
// U = β·U_end with α = a·Z_r + b, β = c·Z_r + d; the back chain and the source give
// U_s = γ·P + δ·U_b with γ = c_b + a_b/Z_g, δ = d_b + b_b/Z_g. So the summed radiated flow is
//   H = (U_lips + U_nostrils)/U_s = (α_f + α_n) / (γ·α_f·α_n + δ·(β_f·α_n + β_n·α_f)) = N/D,
// N and D entire: the zeros of D are the poles (the formants of the branched system, oral and
// nasal), the zeros of N its antiresonances (with the lips closed, α_f → ∞ and the zeros are those
// of the closed oral cavity's chain entry a_f: the side branch's quarter-wave zeros). As the port
// closes, N/D → 1/(γ·α_f + δ·β_f), the unbranched tract; a closed port computes exactly that.
// Everything is written for complex frequency s (rad/s) so that poles and zeros can be found as
// complex roots; the √ω of the boundary-layer losses is continued analytically as √(−js).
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

// Flanagan's radiation load R‖L of an opening (lips, nostrils) at complex frequency s (0 without
// lip radiation).
cplx radiationImpedance(double opening_area_m2, const TractAcoustics& ac, cplx s);

// H = N/D of one tract at any complex s (the sections' frequency-independent constants are
// computed once). Without an open nasal port N = 1 and D is U_source/U_lips.
class TransferFunction {
public:
    TransferFunction(const AreaFunction& af, const TractAcoustics& ac);  // throws std::invalid_argument
    cplx denominator(cplx s) const;                                      // its zeros are the poles of H: the formants
    cplx numerator(cplx s) const;  // its zeros are the zeros of H: the antiresonances
    bool branched() const { return branched_; }

    struct Section {
        double tau, z0, r_sqrt_w, g_sqrt_w, wall_area;  // one sub-section (see the .cpp)
        int parts;
    };

private:
    ChainMatrix chain(const std::vector<Section>& sections, cplx s) const;
    TractAcoustics ac_;
    std::vector<Section> back_, front_, nasal_;  // unbranched: the whole tract is back_
    double lip_area_m2_, nostril_area_m2_ = 0, glottal_admittance_;
    bool branched_ = false;
};

// 20·log10 |N(j2πf)| and 20·log10 |D(j2πf)| at the given frequencies (section-major loops, for
// speed); |H| in dB is their difference.
struct TransferGrid {
    std::vector<double> numerator_db, denominator_db;
};
TransferGrid transferGrid_db(const AreaFunction& af, const TractAcoustics& ac, const std::vector<double>& frequency_hz);

// |H(j2πf)| in dB, H = (U_lips + U_nostrils)/U_glottis.
std::vector<double> transferMagnitude_db(const AreaFunction& af, const TractAcoustics& ac,
                                         const std::vector<double>& frequency_hz);

// The tract cut at its nasal port: glottis → port and port → lips (a section the port falls
// inside is split there). Throws std::invalid_argument unless the port lies strictly inside.
void splitAtNasalPort(const AreaFunction& af, AreaFunction& back, AreaFunction& front);

}  // namespace glossa::acoustics
