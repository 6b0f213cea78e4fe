#include "glossa/acoustics/TractAcoustics.h"

#include <stdexcept>

namespace glossa::acoustics {

TractAcoustics TractAcoustics::lossless() {
    TractAcoustics t;
    t.viscous_thermal_losses = false;
    t.yielding_walls = false;
    t.lip_radiation = false;
    t.glottal_reflection = 1.0;
    return t;
}

static void check(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("acoustics parameter out of range: ") + what);
}

void TractAcoustics::validate() const {
    check(sound_speed_m_s > 200 && sound_speed_m_s < 500, "sound_speed_m_s (200..500)");
    check(air_density_kg_m3 > 0.5 && air_density_kg_m3 < 2, "air_density_kg_m3 (0.5..2)");
    check(air_viscosity_pa_s > 0 && air_viscosity_pa_s < 1e-3, "air_viscosity_pa_s (0..1e-3)");
    check(heat_ratio >= 1 && heat_ratio < 2, "heat_ratio (1..2)");
    check(conduction_over_cp_kg_m_s >= 0, "conduction_over_cp_kg_m_s (>= 0)");
    check(wall_resistance_pa_s_m > 0, "wall_resistance_pa_s_m (> 0)");
    check(wall_mass_kg_m2 > 0, "wall_mass_kg_m2 (> 0)");
    check(waveguide_loss_reference_hz > 0 && waveguide_loss_reference_hz < 20000,
          "waveguide_loss_reference_hz (0..20000)");
    check(glottal_reflection > 0 && glottal_reflection <= 1, "glottal_reflection (0..1]");
    nasal.validate();
}

}  // namespace glossa::acoustics
