// TractAcoustics: the physical constants and loss settings that BOTH acoustic models use —
// the frequency-domain chain matrices (AreaFunction_to_TransferFunction) and the time-domain
// Kelly–Lochbaum waveguide (KellyLochbaumTract) — so that the two describe the same physics.
// SI units. Defaults: ../shared/reference/acoustics.md (Badin & Fant 1984; Maeda 1982; Flanagan 1972).
#pragma once
#include <string>

#include "glossa/acoustics/NasalTract.h"

namespace glossa::acoustics {

struct TractAcoustics {
    double sound_speed_m_s = 350.0;       // c, warm humid air (35 000 cm/s)
    double air_density_kg_m3 = 1.14;      // ρ (1.14e-3 g/cm³)
    double air_viscosity_pa_s = 1.86e-5;  // μ (1.86e-4 poise)
    double heat_ratio = 1.4;              // η = cp/cv
    // λ/cp: heat conduction over specific heat (5.5e-5 cal/(cm·s·°C) / 0.24 cal/(g·°C)), kg/(m·s)
    double conduction_over_cp_kg_m_s = 5.5e-5 / 0.24 * 0.1;
    // Yielding walls, per unit wall area (Maeda 1982): R_w = 1600 dyn·s/cm³, m_w = 1.5 g/cm².
    double wall_resistance_pa_s_m = 1600.0 * 10.0;  // 1 dyn·s/cm³ = 10 Pa·s/m
    double wall_mass_kg_m2 = 1.5 * 10.0;            // 1 g/cm² = 10 kg/m²

    bool viscous_thermal_losses = true;
    bool yielding_walls = true;
    bool lip_radiation = true;  // false: ideal open ends, pressure 0 at the lips and the nostrils

    // The waveguide's viscous/thermal attenuation is frequency-independent: it equals the
    // chain-matrix loss (R/2Z + G·Z/2 per metre) evaluated at this frequency.
    double waveguide_loss_reference_hz = 1000.0;
    // Reflection of the glottal end (1 = closed, an ideal flow source). Both models use it: the
    // waveguide as the glottal end's reflection, the transfer function as the equivalent source
    // resistance Z_g = Z₀(1+r)/(1−r). A real glottis absorbs during its open phase; 0.75 (as in
    // Pink Trombone) widens B1 to the 50–100 Hz of natural vowels and barely moves formants.
    double glottal_reflection = 0.9;

    // The nasal cavity that a frame's open velopharyngeal port couples in (both models), with the
    // same loss settings as the oral tract (NasalTract.h).
    NasalTract nasal = NasalTract::dang1994();

    // Hard walls, no losses, ideal open end, closed glottis: the textbook lossless tube.
    static TractAcoustics lossless();

    // Throws std::invalid_argument naming the first parameter out of range.
    void validate() const;
};

// kOcclusionArea_m2, the area below which a tract counts as closed: AreaFunction.h.
// The smallest area the acoustic models compute with (0.01 mm², a hundred times below an
// occlusion): it keeps the characteristic impedance ρc/A finite where a section is closed.
inline constexpr double kAreaFloor_m2 = 1e-9;

}  // namespace glossa::acoustics
