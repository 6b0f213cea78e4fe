// TongueModes: the linearised tongue's modes of vibration at a held posture and how well each
// is damped — the criterion of Payan & Perrier (1997) and Buchaillard et al. (2009), damping
// "close to and above critical in the 1–20 Hz range" of speech movements.
//
// From M ü + C u̇ + K u = 0 at equilibrium (TongueSimulation::linearise: M lumped, K and C the
// tangents of every force, muscles and contact included): the undamped modes K φ = ω² M φ
// (K's symmetric part; the fibres' velocity terms make it slightly unsymmetric), mass-normalised
// (φᵀMφ = 1), and each mode's damping ratio ζ = φᵀCφ / (2ω) — the classical modal damping
// (Clough & Penzien 2003, §12-5), exact when C is diagonal in the modes, as Rayleigh damping is.
// `exactDampingRatios` gives the ratios of the state-space eigenvalues s = −ζω ± iω√(1 − ζ²) of
// the same system, without that assumption (for tests and checks).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "glossa/biomech/TongueSimulation.h"

namespace glossa::biomech {

struct TongueMode {
    double frequency_hz = 0;   // undamped natural frequency ω/2π
    double damping_ratio = 0;  // ζ (1 = critical)
};

// The posture the tongue holds under constant λ offsets (per muscle name, m): reached from rest
// by a ramp of `ramp_s` and held until `hold_s` — the one computation of a held posture (the
// modes here, and the planning fits: synth/plan/). The tongue creeps towards equilibrium with a
// time constant of ≈ 0.1 s: held /a/ (its table λ) has its TT, TB and TD landmarks within
// 0.13 mm of their place at 1.2 s after 0.35 s (the fits' hold, VowelFitSettings), within
// 0.005 mm after 0.6 s (the default, for the modes: a linearisation at a state still moving by a
// few mm/s gives other modes — /a/'s first at 29.7 Hz, ζ 3.15, after 0.35 s; 25.6 Hz, ζ 4.32 after
// 0.6 s).
TongueFrame heldPosture(TongueSimulation& sim, const std::vector<std::string>& muscles,
                        const std::vector<double>& lambda_offset_m, double ramp_s = 0.1, double hold_s = 0.6);

// The posture held under the λ offsets per muscle name (as heldPosture), and the tongue
// linearised there. Throws std::invalid_argument for a muscle the model lacks.
struct HeldLinearisation {
    TongueFrame frame;
    TongueSimulation::Linearisation lin;
};
HeldLinearisation holdAndLinearise(TongueSimulation& sim, const std::map<std::string, double>& lambda_offset_m);

// Modes in increasing frequency. Throws std::runtime_error when K is not positive definite on
// the free dofs (not an equilibrium that can hold).
std::vector<TongueMode> tongueModes(const TongueSimulation::Linearisation& lin);

// The state-space eigenvalues' (frequency |s|/2π, ratio −Re s/|s|) for the under-damped pairs
// (Im s > 0); over-damped modes have real eigenvalues and ratios above 1 and are not listed.
std::vector<TongueMode> underdampedModes(const TongueSimulation::Linearisation& lin);

}  // namespace glossa::biomech
