// Renders the sound of a (time-varying) area function. Each sample runs the parts of the sound,
// each with its own state (reset(), tick()), in signal-flow order:
//   1. GlottalSource: LF flow with jitter and shimmer, and aspiration noise, against the back
//      pressure of the cavity (ClosedTractVoicing::drive());
//   2. Constriction: the narrowest section in series with the glottis passes part of the flow
//      and dams the rest;
//   3. ClosedTractVoicing: the dammed flow fills the cavity, whose yielding walls radiate;
//   4. KellyLochbaumTract: the waveguide, from the glottis to the lips, with the nasal tract as
//      a side branch at the velopharyngeal port while any frame opens it (NasalTract.h);
//   5. Frication and ReleaseBurst: noise pressure at the constriction, for the next sample;
//   6. radiation: p = ρ/(4π·r)·dU/dt of the lips', the nostrils' and the walls' flow, read back at
//      the output rate by band-limited interpolation.
// The shape and the controls change at control rate (every 0.5 ms; coefficients ramp between).
//
// Tract lengths that are not a multiple of Δz = c/(2·fs): the tract always has N sections, N
// fixed for the whole render from the longest frame (N = ⌈2·L_max·K·fs/c⌉ with oversampling K),
// and the waveguide runs at its own rate fs_sim(t) = N·c/(2·L(t)) ≥ K·fs (Story's scheme,
// acoustics.md, extended to a length that varies in time: the simulation clock follows L(t)
// smoothly, so there is never a change of N and never a click).
// Each frame is resampled onto the N sections by volume-preserving averaging; where an area step
// falls inside a section this moves the formants by up to ≈ 0.5 %/K for a 7:1 step (first order
// in the section length), hence the default K = 2.
//
// The nasal branch: each frame's port area (AreaFunction::nasal_port_area_m2) is a control,
// interpolated between frames like the areas. The nose has M = round(L_nose/Δz) sections of the
// waveguide's Δz and joins the junction nearest the port, both fixed for the render from the frame
// whose port is widest; so the nose is within Δz/2 of its length there (≤ 1 mm at 44.1 kHz,
// K = 2), its length follows the tract's as L(t) changes (M·L(t)/N), and other frames' ports join
// at that junction. A render in which no frame opens the port is that of the unbranched tract,
// bit for bit; so is every sample before a port starts to open.
#pragma once
#include <functional>
#include <vector>

#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/SourceSettings.h"
#include "glossa/acoustics/TractAcoustics.h"
#include "glossa/acoustics/Waveform.h"

namespace glossa::acoustics {

// Glottal controls, piecewise-linear in time (held outside the given times).
struct SourceControls {
    std::vector<double> time_s, f0_hz, voicing, aspiration;  // voicing, aspiration in 0..1
    static SourceControls constant(double f0_hz, double voicing = 1, double aspiration = 0);
    void at(double t, double& f0_hz, double& voicing, double& aspiration) const;
};

struct RenderSettings {
    double sample_rate_hz = 44100;
    TractAcoustics acoustics;
    VoiceSettings voice;
    NoiseSettings noise;
    double control_period_s = 0.0005;  // shape and source updates; coefficients ramp in between
    int oversampling = 2;              // waveguide rate ≥ oversampling × sample_rate_hz (1..8)
    void validate() const;             // throws std::invalid_argument
};

// Radiated pressure (Pa at 1 m) from start_s to end_s. Throws SimulationError (naming the time)
// if the waveguide produces a non-finite value. progress(fraction) is called every 10 ms of
// sound (an exception thrown from it stops the render).
Waveform renderSound(const AreaFunctionSequence& tract, const SourceControls& source, double start_s, double end_s,
                     const RenderSettings& settings, const std::function<void(double)>& progress = {});

}  // namespace glossa::acoustics
